// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>

#include "nn/bf16_gemm.h"
#include "nn/im2col.h"

namespace calligraphy::nn::bf16 {

/// A bf16 convolution as an *implicit* matrix product: nothing is unfolded. The product is
/// Cᵀ (output positions × filters) = colsᵀ · W'ᵀ with the inner dimension in the order
/// (ky, kx, channel pair). Each input image is first rounded into a padded copy with a word
/// per pair of channels (row y: C/2 lines of the row's words), so that row (oy, ox) of colsᵀ
/// is K·K runs of C/2 words, one line apart, starting at (oy·s + ky, ox·s + kx): the kernel
/// broadcasts them from there. The filters are the right operand (pair panels of W reordered
/// to (ky, kx, c), packed once per evaluator); the kernel stores its tiles of 8 positions ×
/// 32 filters straight into the NCHW output with the bias and the ReLU. im2col's unfolding
/// wrote K² times the input (a quarter of the convolutions' time); the padded copy is about
/// its size. Sums run in a fixed order whatever the thread count; they differ from the
/// unfolded product's by that order only.

/// Whether this CPU and `g` allow it: AVX512_BF16 and an even channel count.
bool convolvesImplicitly(const ConvGeometry& g);

/// W (filters × C × K × K, PyTorch's layout) as the product's right operand. Returns its pairs.
int packFilters(const float* weight, int filters, const ConvGeometry& g, WordBuffer& packed);

/// output (batch NCHW maps: filters × outH × outW) = bias + the convolution of `input` (batch
/// NCHW maps of g), then max(0, ·) where `relu`. Runs on the engine's threads.
void convolve(const float* input, int batch, const ConvGeometry& g, int filters,
              const std::uint32_t* packedFilters, const float* bias, bool relu, float* output);

}  // namespace calligraphy::nn::bf16
