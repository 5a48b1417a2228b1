// SPDX-License-Identifier: Apache-2.0
#include "nn/activations.h"

#include <stdexcept>

namespace calligraphy::nn {

namespace {

// y = f(x) into a tensor of the input's shape.
void forwardElementwise(Activation activation, const Tensor& input, Tensor& output) {
    output.resize(input.shape());
    activateInParallel(activation, input.data(), output.data(), input.size());
}

// dx = g(y, dy) elementwise, for activations whose derivative is a function of their output.
template <typename Gradient>
void backwardFromOutput(const Tensor& input, const Tensor& output, const Tensor& gradOutput,
                        Tensor& gradInput, Gradient g) {
    gradInput.resize(input.shape());
    const float* y = output.data();
    const float* dy = gradOutput.data();
    float* dx = gradInput.data();
    for (std::size_t i = 0, n = input.size(); i < n; ++i) {
        dx[i] = g(y[i], dy[i]);
    }
}

}  // namespace

void ReLU::forward(const Tensor& input, Tensor& output) {
    forwardElementwise(Activation::Relu, input, output);
}

void ReLU::forwardInPlace(Tensor& data) {
    activateInParallel(Activation::Relu, data.data(), data.data(), data.size());
}

void ReLU::backward(const Tensor& input, const Tensor& output, const Tensor& gradOutput,
                    Tensor& gradInput) {
    backwardFromOutput(input, output, gradOutput, gradInput,
                       [](float y, float dy) { return y > 0.0f ? dy : 0.0f; });
}

void Sigmoid::forward(const Tensor& input, Tensor& output) {
    forwardElementwise(Activation::Sigmoid, input, output);
}

void Sigmoid::forwardInPlace(Tensor& data) {
    activateInParallel(Activation::Sigmoid, data.data(), data.data(), data.size());
}

void Sigmoid::backward(const Tensor& input, const Tensor& output, const Tensor& gradOutput,
                       Tensor& gradInput) {
    backwardFromOutput(input, output, gradOutput, gradInput,
                       [](float y, float dy) { return dy * y * (1.0f - y); });
}

std::string Reshape::describe() const {
    return "reshape " + std::to_string(c_) + "x" + std::to_string(h_) + "x" + std::to_string(w_);
}

Shape Reshape::outputShape(const Shape& input) const {
    const Shape output{input.n, c_, h_, w_};
    if (output.itemSize() != input.itemSize()) {
        throw std::invalid_argument(describe() + ": cannot take input " + input.str());
    }
    return output;
}

void Reshape::forward(const Tensor& input, Tensor& output) {
    output = input;
    output.reshape(outputShape(input.shape()));
}

void Reshape::forwardInPlace(Tensor& data) {
    data.reshape(outputShape(data.shape()));
}

void Reshape::backward(const Tensor& input, const Tensor& /*output*/, const Tensor& gradOutput,
                       Tensor& gradInput) {
    gradInput = gradOutput;
    gradInput.reshape(input.shape());
}

}  // namespace calligraphy::nn
