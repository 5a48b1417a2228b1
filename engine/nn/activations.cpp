#include "nn/activations.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/parallel.h"

namespace calligraphy::nn {

namespace {

// out[i] = f(in[i]) over both cores in fixed blocks (in may be out); elementwise, so the
// result does not depend on the thread count.
template <typename Function>
void mapElements(const float* in, float* out, std::size_t n, Function f) {
    constexpr std::size_t kBlock = std::size_t{1} << 15;
    parallelFor((n + kBlock - 1) / kBlock,
                [&](std::size_t block) {
                    const std::size_t end = std::min(n, (block + 1) * kBlock);
                    for (std::size_t i = block * kBlock; i < end; ++i) {
                        out[i] = f(in[i]);
                    }
                },
                kBlock);
}

// Lambdas, not functions: each is its own type, so mapElements inlines (and vectorises) it.
const auto relu = [](float x) { return x > 0.0f ? x : 0.0f; };
const auto sigmoid = [](float x) { return 1.0f / (1.0f + std::exp(-x)); };

// y = f(x) into a tensor of the input's shape.
template <typename Function>
void forwardElementwise(const Tensor& input, Tensor& output, Function f) {
    output.resize(input.shape());
    mapElements(input.data(), output.data(), input.size(), f);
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
    forwardElementwise(input, output, relu);
}

void ReLU::forwardInPlace(Tensor& data) {
    mapElements(data.data(), data.data(), data.size(), relu);
}

void ReLU::backward(const Tensor& input, const Tensor& output, const Tensor& gradOutput,
                    Tensor& gradInput) {
    backwardFromOutput(input, output, gradOutput, gradInput,
                       [](float y, float dy) { return y > 0.0f ? dy : 0.0f; });
}

void Sigmoid::forward(const Tensor& input, Tensor& output) {
    forwardElementwise(input, output, sigmoid);
}

void Sigmoid::forwardInPlace(Tensor& data) {
    mapElements(data.data(), data.data(), data.size(), sigmoid);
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
