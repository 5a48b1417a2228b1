#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The machine's single-precision matrix-multiply peak as Eigen reaches it on large matrices,
# compiled for this CPU (-march=native) with OpenMP on all cores — the yardstick the evaluator's
# throughput is compared against (docs/performance.md). Not a test, not part of the build: a
# native build cannot be shipped, which is why the product uses OpenBLAS's run-time dispatch.
set -euo pipefail
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cat >"$work/peak.cpp" <<'CPP'
#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <cstdio>
int main() {
    for (int n : {1024, 2048}) {
        Eigen::MatrixXf a = Eigen::MatrixXf::Random(n, n), b = Eigen::MatrixXf::Random(n, n), c(n, n);
        c.noalias() = a * b;
        double best = 1e9;
        for (int r = 0; r < 7; ++r) {
            const auto t0 = std::chrono::steady_clock::now();
            c.noalias() = a * b;
            best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        }
        std::printf("Eigen sgemm %d^3: %.1f GFLOP/s (best of 7, %d threads)\n", n, 2.0 * n * n * n / best / 1e9,
                    Eigen::nbThreads());
    }
}
CPP
g++ -O3 -march=native -fopenmp -DNDEBUG -I/usr/include/eigen3 "$work/peak.cpp" -o "$work/peak"
"$work/peak"
