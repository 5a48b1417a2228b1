// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstddef>

namespace calligraphy::nn {

/// The elementwise activations a layer can apply to its own output in the same pass over
/// memory (Layer::inferActivated) instead of a separate layer reading it back.
enum class Activation {
    None,
    Relu,     ///< max(0, x)
    Sigmoid,  ///< 1 / (1 + e^−x)
};

/// out[i] = f(in[i]) for i < count (`in` may be `out`), on the calling thread. The sigmoid's e^x is
/// our own (a degree-7 polynomial after range reduction, within 2 ulp of std::exp): libm's is
/// scalar, and the auto-encoder's last layer spent 4 % of a generation in it. The same
/// arithmetic runs on 16 lanes where the CPU has AVX-512 and one at a time elsewhere, so the
/// values are the same on both paths.
void activate(Activation activation, const float* in, float* out, std::size_t count);

/// activate() over a whole tensor's worth of values, in fixed blocks on the engine's threads.
void activateInParallel(Activation activation, const float* in, float* out, std::size_t count);

/// The sigmoid of one value as activate() computes it on a CPU without AVX-512 (the tests
/// hold the two paths to the same bits).
float portableSigmoid(float x);

}  // namespace calligraphy::nn
