#pragma once

#include "nn/bf16_gemm.h"
#include "nn/im2col.h"

namespace calligraphy::nn::bf16 {

/// im2col straight into a bf16 product's right operand (pair panels, bf16_gemm.h): the same
/// words as im2col followed by packPanels, without the fp32 columns in between — which are
/// twice the panels' size and were a quarter of a convolution's time.
///
/// With an even kernel and an even stride, each pair of unfolded rows is kernel offsets kx and
/// kx + 1 of one channel and row, so each of its words is two *neighbouring* values of a padded
/// map row: a map row rounded to bf16 (32 values, one register) gives a whole output row's
/// words by one permutation.

/// Whether this CPU and `g` allow it: AVX512_BF16, an even kernel and stride, and the map
/// rows that the AVX-512 unfolding takes (nn/im2col_avx512.h).
bool unfoldsToPanels(const ConvGeometry& g);

/// The pair panels of im2col(input, batch, g): (channels·K·K) × (batch·outH·outW).
void unfoldToPanels(const float* input, int batch, const ConvGeometry& g, WordBuffer& packed);

}  // namespace calligraphy::nn::bf16
