#include "nn/activations.h"

#include <cmath>
#include <stdexcept>

namespace calligraphy::nn {

void ReLU::forward(const Tensor& input, Tensor& output) {
    output.resize(input.shape());
    const float* in = input.data();
    float* out = output.data();
    for (std::size_t i = 0, n = input.size(); i < n; ++i) {
        out[i] = in[i] > 0.0f ? in[i] : 0.0f;
    }
}

void ReLU::backward(const Tensor& input, const Tensor& output, const Tensor& gradOutput,
                    Tensor& gradInput) {
    gradInput.resize(input.shape());
    const float* y = output.data();
    const float* dy = gradOutput.data();
    float* dx = gradInput.data();
    for (std::size_t i = 0, n = input.size(); i < n; ++i) {
        dx[i] = y[i] > 0.0f ? dy[i] : 0.0f;
    }
}

void Sigmoid::forward(const Tensor& input, Tensor& output) {
    output.resize(input.shape());
    const float* in = input.data();
    float* out = output.data();
    for (std::size_t i = 0, n = input.size(); i < n; ++i) {
        out[i] = 1.0f / (1.0f + std::exp(-in[i]));
    }
}

void Sigmoid::backward(const Tensor& input, const Tensor& output, const Tensor& gradOutput,
                       Tensor& gradInput) {
    gradInput.resize(input.shape());
    const float* y = output.data();
    const float* dy = gradOutput.data();
    float* dx = gradInput.data();
    for (std::size_t i = 0, n = input.size(); i < n; ++i) {
        dx[i] = dy[i] * y[i] * (1.0f - y[i]);
    }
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

void Reshape::backward(const Tensor& input, const Tensor& /*output*/, const Tensor& gradOutput,
                       Tensor& gradInput) {
    gradInput = gradOutput;
    gradInput.reshape(input.shape());
}

}  // namespace calligraphy::nn
