// SPDX-License-Identifier: Apache-2.0
#pragma once

#include "nn/layer.h"

namespace calligraphy::nn {

/// An elementwise activation y = f(x): the output has the input's shape, computed in place
/// where the network allows; backward reads only the output (f' is a function of y).
class ElementwiseActivation : public Layer {
  public:
    Shape outputShape(const Shape& input) const override { return input; }
    bool worksInPlace() const override { return true; }
};

/// max(0, x), elementwise. Backward passes the gradient where the output is positive.
class ReLU : public ElementwiseActivation {
  public:
    std::string describe() const override { return "relu"; }
    Activation activation() const override { return Activation::Relu; }
    void forward(const Tensor& input, Tensor& output) override;
    void forwardInPlace(Tensor& data) override;
    void backward(const Tensor& input, const Tensor& output, const Tensor& gradOutput,
                  Tensor& gradInput) override;
};

/// 1 / (1 + e^−x), elementwise (nn/activation.h's e^x). Backward: dy · y · (1 − y).
class Sigmoid : public ElementwiseActivation {
  public:
    std::string describe() const override { return "sigmoid"; }
    Activation activation() const override { return Activation::Sigmoid; }
    void forward(const Tensor& input, Tensor& output) override;
    void forwardInPlace(Tensor& data) override;
    void backward(const Tensor& input, const Tensor& output, const Tensor& gradOutput,
                  Tensor& gradInput) override;
};

/// Reinterprets each item as another c×h×w of the same size (Table 1's dense → 128×4×4).
class Reshape : public Layer {
  public:
    Reshape(int channels, int height, int width) : c_(channels), h_(height), w_(width) {}
    std::string describe() const override;
    Shape outputShape(const Shape& input) const override;
    void forward(const Tensor& input, Tensor& output) override;
    bool worksInPlace() const override { return true; }
    void forwardInPlace(Tensor& data) override;
    void backward(const Tensor& input, const Tensor& output, const Tensor& gradOutput,
                  Tensor& gradInput) override;

  private:
    int c_, h_, w_;
};

}  // namespace calligraphy::nn
