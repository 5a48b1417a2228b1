// SPDX-License-Identifier: Apache-2.0
#pragma once

// Helpers for the tests that results do not depend on the engine's thread count or the CPU.

#include <gtest/gtest.h>

#include <cstdlib>
#include <utility>

#include "nn/bf16_gemm.h"

namespace calligraphy::testing {

/// run() with CALLIGRAPHY_THREADS=1, then =2 (unset afterwards): the two results.
template <typename Run>
auto onOneThreadThenTwo(Run run) {
    ::setenv("CALLIGRAPHY_THREADS", "1", 1);
    auto one = run();
    ::setenv("CALLIGRAPHY_THREADS", "2", 1);
    auto two = run();
    ::unsetenv("CALLIGRAPHY_THREADS");
    return std::make_pair(std::move(one), std::move(two));
}

}  // namespace calligraphy::testing

/// Skips the test on a CPU without the bf16 kernels (AVX512_BF16).
#define SKIP_WITHOUT_BF16()                            \
    if (!::calligraphy::nn::bf16::cpuSupported()) {    \
        GTEST_SKIP() << "this CPU has no AVX512_BF16"; \
    }
