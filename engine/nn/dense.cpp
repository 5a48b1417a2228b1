// SPDX-License-Identifier: Apache-2.0
#include "nn/dense.h"

#include <stdexcept>

#include "nn/gemm.h"

namespace calligraphy::nn {

Dense::Dense(int inFeatures, int outFeatures) : in_(inFeatures), out_(outFeatures) {
    if (in_ <= 0 || out_ <= 0) {
        throw std::invalid_argument("Dense: feature counts must be positive");
    }
    weight_.assign(static_cast<std::size_t>(in_) * out_, 0.0f);
    weightGrad_.assign(weight_.size(), 0.0f);
    bias_.assign(static_cast<std::size_t>(out_), 0.0f);
    biasGrad_.assign(bias_.size(), 0.0f);
}

std::string Dense::describe() const {
    return "dense " + std::to_string(in_) + "->" + std::to_string(out_);
}

Shape Dense::outputShape(const Shape& input) const {
    if (input.itemSize() != static_cast<std::size_t>(in_)) {
        throw std::invalid_argument(describe() + ": cannot take input " + input.str());
    }
    return {input.n, out_, 1, 1};
}

void Dense::forward(const Tensor& input, Tensor& output) {
    output.resize(outputShape(input.shape()));
    const int n = input.shape().n;
    for (int i = 0; i < n; ++i) {
        std::copy(bias_.begin(), bias_.end(), output.item(i));
    }
    // Y (N × O) = X (N × I) · Wᵀ + 1·bᵀ
    gemm(false, true, n, out_, in_, 1.0f, input.data(), in_, weight_.data(), in_, 1.0f,
         output.data(), out_);
}

void Dense::infer(const Tensor& input, Tensor& output, Precision precision) {
    inferActivated(input, output, precision, Activation::None);
}

void Dense::inferActivated(const Tensor& input, Tensor& output, Precision precision,
                           Activation activation) {
    if (precision == Precision::Fp32) {
        forward(input, output);
        activateInParallel(activation, output.data(), output.data(), output.size());
        return;
    }
    const bf16::WordBuffer& weights = packedWeight_.words([&](bf16::WordBuffer& words) {
        bf16::packPanels(weight_.data(), in_, true, in_, out_, words);
        return (in_ + 1) / 2;
    });
    output.resize(outputShape(input.shape()));
    const int n = input.shape().n;
    static thread_local bf16::WordBuffer packedInput;
    bf16::packRows(input.data(), in_, false, n, in_, packedInput);
    // Y (N × O) = X · Wᵀ + 1·bᵀ, the bias and the ReLU applied as the product stores Y.
    bf16::ProductStore store;
    store.c = output.data();
    store.ldc = out_;
    store.columnBias = bias_.data();
    store.relu = activation == Activation::Relu;
    bf16::multiply(n, out_, packedWeight_.pairs(), packedInput.data(), weights.data(), store);
    if (!store.relu) {
        activateInParallel(activation, output.data(), output.data(), output.size());
    }
}

void Dense::backward(const Tensor& input, const Tensor& /*output*/, const Tensor& gradOutput,
                     Tensor& gradInput) {
    packedWeight_.markStale();  // an optimiser step follows
    const int n = input.shape().n;
    for (int o = 0; o < out_; ++o) {
        double sum = 0;
        for (int i = 0; i < n; ++i) {
            sum += gradOutput.item(i)[o];
        }
        biasGrad_[static_cast<std::size_t>(o)] += static_cast<float>(sum);
    }
    // dW (O × I) += dYᵀ (O × N) · X (N × I)
    gemm(true, false, out_, in_, n, 1.0f, gradOutput.data(), out_, input.data(), in_, 1.0f,
         weightGrad_.data(), in_);
    // dX (N × I) = dY (N × O) · W (O × I)
    gradInput.resize(input.shape());
    gemm(false, false, n, in_, out_, 1.0f, gradOutput.data(), out_, weight_.data(), in_, 0.0f,
         gradInput.data(), in_);
}

std::vector<Parameter> Dense::parameters() {
    packedWeight_.markStale();  // the caller may write the weights
    return {{"weight", {out_, in_, 1, 1}, &weight_, &weightGrad_},
            {"bias", {1, out_, 1, 1}, &bias_, &biasGrad_}};
}

}  // namespace calligraphy::nn
