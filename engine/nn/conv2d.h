// SPDX-License-Identifier: Apache-2.0
#pragma once

#include "nn/bf16_weights.h"
#include "nn/im2col.h"
#include "nn/layer.h"

namespace calligraphy::nn {

/// 2-D convolution (the paper's Eq. 1 without the activation), square kernels:
/// out[n][f][oy][ox] = b[f] + Σ_c,ky,kx W[f][c][ky][kx] · in[n][c][oy·s − p + ky][ox·s − p + kx].
/// Weight layout F×C×K×K (PyTorch's). Input C×H×W → F×Ho×Wo with Ho = (H + 2p − K)/s + 1.
/// Implemented as im2col + one matrix product over the whole batch (bf16: an implicit product).
class Conv2d : public Layer {
  public:
    Conv2d(int inChannels, int outChannels, int kernel, int stride, int pad);

    std::string describe() const override;
    Shape outputShape(const Shape& input) const override;
    void forward(const Tensor& input, Tensor& output) override;
    void infer(const Tensor& input, Tensor& output, Precision precision) override;
    void inferActivated(const Tensor& input, Tensor& output, Precision precision,
                        Activation activation) override;
    void backward(const Tensor& input, const Tensor& output, const Tensor& gradOutput,
                  Tensor& gradInput) override;
    std::vector<Parameter> parameters() override;

    int inChannels() const { return in_; }
    int outChannels() const { return out_; }
    int kernel() const { return k_; }

  private:
    ConvGeometry geometry(const Shape& input) const;
    void run(const Tensor& input, Tensor& output, Precision precision, Activation activation);
    /// The bf16 pass as an implicit product (nn/bf16_convolution.h), where the CPU and the
    /// channel count allow it.
    void runImplicit(const Tensor& input, Tensor& output, const ConvGeometry& g,
                     Activation activation);

    int in_, out_, k_, stride_, pad_;
    std::vector<float> weight_, bias_, weightGrad_, biasGrad_;
    FloatBuffer cols_, product_;         // scratch
    bf16::PackedWeights packedWeight_;   // W (F × C·K·K) as pair rows
    bf16::PackedWeights packedFilters_;  // W reordered to (ky, kx, c), as pair panels
};

}  // namespace calligraphy::nn
