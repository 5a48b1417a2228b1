// SPDX-License-Identifier: Apache-2.0
#include "nn/precision.h"

#include <cstdlib>
#include <string>

#include "core/errors.h"
#include "nn/bf16_gemm.h"

namespace calligraphy::nn {

std::string_view precisionName(Precision precision) {
    return precision == Precision::Bf16 ? "bf16" : "fp32";
}

Precision scoringPrecision() {
    const char* chosen = std::getenv("CALLIGRAPHY_PRECISION");
    if (chosen == nullptr || *chosen == '\0') {
        return bf16::cpuSupported() ? Precision::Bf16 : Precision::Fp32;
    }
    const std::string name = chosen;
    if (name == "fp32") {
        return Precision::Fp32;
    }
    if (name == "bf16") {
        if (!bf16::cpuSupported()) {
            throw InputError(
                "CALLIGRAPHY_PRECISION=bf16: this CPU has no AVX512_BF16 instructions (use fp32, "
                "or leave the variable unset to choose automatically)");
        }
        return Precision::Bf16;
    }
    throw InputError("CALLIGRAPHY_PRECISION=" + name + ": not a precision (fp32 or bf16)");
}

}  // namespace calligraphy::nn
