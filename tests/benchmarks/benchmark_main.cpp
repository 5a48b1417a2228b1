// SPDX-License-Identifier: Apache-2.0
// The benchmarks' main(): the engine's start-up set-up (nn/gemm.h), as app/main.cpp does it,
// then Google Benchmark's own main.

#include <benchmark/benchmark.h>

#include "nn/gemm.h"

int main(int argc, char** argv) {
    calligraphy::nn::initialiseBlas();
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) {
        return 1;
    }
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
