// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <string_view>

namespace calligraphy::nn {

/// The arithmetic of a network's inference passes. Training is always fp32.
enum class Precision {
    Fp32,  ///< IEEE single precision throughout
    Bf16,  ///< matrix products on bf16 operands with fp32 sums (nn/bf16_gemm.h); the rest fp32
};

std::string_view precisionName(Precision precision);

/// The precision the evaluators score strokes at: CALLIGRAPHY_PRECISION (`fp32` or `bf16`)
/// where it is set, else bf16 where the CPU has AVX512_BF16, else fp32. Throws InputError
/// naming the variable for any other value, and for bf16 on a CPU without AVX512_BF16.
/// Read at every call (cheap), so a test or a tool may change it between passes.
Precision scoringPrecision();

}  // namespace calligraphy::nn
