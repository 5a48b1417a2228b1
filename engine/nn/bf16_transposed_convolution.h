// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>

#include "nn/bf16_gemm.h"

namespace calligraphy::nn::bf16 {

/// A transposed convolution (out[co][iy·s − p + ky][ix·s − p + kx] += W[ci][co][ky][kx] ·
/// in[ci][iy][ix]) as s² implicit products (bf16_convolution.h), one per output *phase*: the
/// outputs (oy, ox) with the same ((oy + p) mod s, (ox + p) mod s) are reached by the same
/// taps of the kernel, ky = ry + t·s, from input rows iy = ⌊(oy + p)/s⌋ − t — a small ordinary
/// convolution over the input. Each output is computed once, where the unfolded form wrote
/// Cout·K² columns per input position and folded them back (a third of the auto-encoder's
/// decoder); the sums differ from it by their order only.
struct TransposedGeometry {
    int inChannels, inHeight, inWidth;
    int outChannels, outHeight, outWidth;
    int kernel, stride, pad;
};

/// Whether this CPU and `g` allow it: AVX512_BF16, an even input channel count, a kernel at
/// least the stride (every phase has a tap), and at least 16 output channels (the products'
/// 32 columns; a single output map stays with the unfolded form).
bool transposesImplicitly(const TransposedGeometry& g);

/// W (inChannels × outChannels × K × K, PyTorch's layout) as the phases' filters, one after
/// another.
void packTransposedFilters(const float* weight, const TransposedGeometry& g, WordBuffer& packed);

/// output (batch NCHW maps: outChannels × outHeight × outWidth) = bias + the transposed
/// convolution of `input`, then max(0, ·) where `relu`. Runs on the engine's threads.
void convolveTransposed(const float* input, int batch, const TransposedGeometry& g,
                        const std::uint32_t* packedFilters, const float* bias, bool relu,
                        float* output);

}  // namespace calligraphy::nn::bf16
