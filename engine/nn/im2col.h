// SPDX-License-Identifier: Apache-2.0
#pragma once

#include "nn/activation.h"

namespace calligraphy::nn {

/// Geometry of a square-kernel convolution over one map size.
struct ConvGeometry {
    int channels, height, width;  ///< the input map (of the convolution in its forward sense)
    int kernel, stride, pad;
    int outHeight, outWidth;  ///< (height + 2·pad − kernel) / stride + 1, likewise for width
};

/// Unfolds a batch of `batch` NCHW maps into columns for one matrix product:
/// cols[(c·K + ky)·K + kx][(n·outH + oy)·outW + ox] = in[n][c][oy·s − p + ky][ox·s − p + kx]
/// (0 outside the map). cols is (channels·K·K) × (batch·outH·outW), row-major.
void im2col(const float* input, int batch, const ConvGeometry& g, float* cols);

/// The adjoint of im2col: ADDS each column entry back onto the map position it came from.
/// `output` (batch NCHW maps of the input geometry) must be initialised by the caller.
void col2im(const float* cols, int batch, const ConvGeometry& g, float* output);

/// col2im into maps that start at their channel's bias (g.channels values) and end with
/// `activation` — a transposed convolution's whole output, each map in one pass while it is
/// in cache. `output` need not be initialised.
void col2imBiased(const float* cols, int batch, const ConvGeometry& g, const float* channelBias,
                  Activation activation, float* output);

/// NCHW (batch × channels × spatial) ⇄ channel-major (channels × batch·spatial), the layout
/// the convolution products produce and consume.
void batchToChannelMajor(const float* nchw, int batch, int channels, int spatial, float* cm);
void channelMajorToBatch(const float* cm, int batch, int channels, int spatial, float* nchw);

}  // namespace calligraphy::nn
