// SPDX-License-Identifier: Apache-2.0
#pragma once

#include "nn/bf16_weights.h"
#include "nn/im2col.h"
#include "nn/layer.h"

namespace calligraphy::nn {

/// 2-D transposed convolution ("deconvolution", the paper's Eq. 2 without the activation):
/// the adjoint of Conv2d with the same kernel, stride and pad, plus a bias. Weight layout
/// Cin×Cout×K×K (PyTorch's ConvTranspose2d). Input Cin×H×W → Cout×Ho×Wo with
/// Ho = (H − 1)·s − 2p + K. Implemented as one matrix product + col2im over the whole batch; at
/// bf16, where bf16::transposesImplicitly, as one implicit product per output phase.
class ConvTranspose2d : public Layer {
  public:
    ConvTranspose2d(int inChannels, int outChannels, int kernel, int stride, int pad);

    std::string describe() const override;
    Shape outputShape(const Shape& input) const override;
    void forward(const Tensor& input, Tensor& output) override;
    void infer(const Tensor& input, Tensor& output, Precision precision) override;
    void inferActivated(const Tensor& input, Tensor& output, Precision precision,
                        Activation activation) override;
    void backward(const Tensor& input, const Tensor& output, const Tensor& gradOutput,
                  Tensor& gradInput) override;
    std::vector<Parameter> parameters() override;

  private:
    // The geometry of the equivalent forward convolution: from the output map to the input.
    ConvGeometry geometry(const Shape& input) const;
    void run(const Tensor& input, Tensor& output, Precision precision, Activation activation);

    int in_, out_, k_, stride_, pad_;
    std::vector<float> weight_, bias_, weightGrad_, biasGrad_;
    FloatBuffer cols_, channelMajor_;    // scratch
    bf16::PackedWeights packedWeight_;   // Wᵀ (Cout·K·K × Cin) as pair rows
    bf16::PackedWeights packedFilters_;  // per output phase (bf16_transposed_convolution.h)
};

}  // namespace calligraphy::nn
