// SPDX-License-Identifier: Apache-2.0
#pragma once

#include "nn/bf16_weights.h"
#include "nn/layer.h"

namespace calligraphy::nn {

/// Fully connected layer: out[n][o] = b[o] + Σ_i W[o][i] · in[n][i], weight layout O×I
/// (PyTorch's Linear). Takes any input whose c·h·w is I (flattened in NCHW order) and gives
/// {n, O, 1, 1}.
class Dense : public Layer {
  public:
    Dense(int inFeatures, int outFeatures);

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
    int in_, out_;
    std::vector<float> weight_, bias_, weightGrad_, biasGrad_;
    bf16::PackedWeights packedWeight_;  // Wᵀ (I × O) as pair panels
};

}  // namespace calligraphy::nn
