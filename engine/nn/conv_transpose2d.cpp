// SPDX-License-Identifier: Apache-2.0
#include "nn/conv_transpose2d.h"

#include <stdexcept>

#include "nn/batch_chunks.h"
#include "nn/bf16_transposed_convolution.h"
#include "nn/gemm.h"

namespace calligraphy::nn {

ConvTranspose2d::ConvTranspose2d(int inChannels, int outChannels, int kernel, int stride, int pad)
    : in_(inChannels), out_(outChannels), k_(kernel), stride_(stride), pad_(pad) {
    if (in_ <= 0 || out_ <= 0 || k_ <= 0 || stride_ <= 0 || pad_ < 0) {
        throw std::invalid_argument(
            "ConvTranspose2d: channels, kernel and stride must be positive");
    }
    const std::size_t weights = static_cast<std::size_t>(in_) * out_ * k_ * k_;
    weight_.assign(weights, 0.0f);
    weightGrad_.assign(weights, 0.0f);
    bias_.assign(static_cast<std::size_t>(out_), 0.0f);
    biasGrad_.assign(static_cast<std::size_t>(out_), 0.0f);
}

std::string ConvTranspose2d::describe() const {
    return "convtranspose2d " + std::to_string(in_) + "->" + std::to_string(out_) + " k" +
           std::to_string(k_) + " s" + std::to_string(stride_) + " p" + std::to_string(pad_);
}

ConvGeometry ConvTranspose2d::geometry(const Shape& input) const {
    const int outH = (input.h - 1) * stride_ - 2 * pad_ + k_;
    const int outW = (input.w - 1) * stride_ - 2 * pad_ + k_;
    if (input.c != in_ || input.h <= 0 || input.w <= 0 || outH <= 0 || outW <= 0) {
        throw std::invalid_argument(describe() + ": cannot take input " + input.str());
    }
    // Channels of the unfolded map are the output channels; the "output" grid is our input.
    return {out_, outH, outW, k_, stride_, pad_, input.h, input.w};
}

Shape ConvTranspose2d::outputShape(const Shape& input) const {
    const ConvGeometry g = geometry(input);
    return {input.n, out_, g.height, g.width};
}

void ConvTranspose2d::forward(const Tensor& input, Tensor& output) {
    run(input, output, Precision::Fp32, Activation::None);
}

void ConvTranspose2d::infer(const Tensor& input, Tensor& output, Precision precision) {
    run(input, output, precision, Activation::None);
}

void ConvTranspose2d::inferActivated(const Tensor& input, Tensor& output, Precision precision,
                                     Activation activation) {
    run(input, output, precision, activation);
}

void ConvTranspose2d::run(const Tensor& input, Tensor& output, Precision precision,
                          Activation activation) {
    const ConvGeometry g = geometry(input.shape());
    const int n = input.shape().n;
    const int spatial = input.shape().h * input.shape().w;
    const int rows = out_ * k_ * k_;
    output.resize(outputShape(input.shape()));
    const std::size_t inputItem = input.shape().itemSize(), outputItem = output.shape().itemSize();
    const int chunk = imagesPerChunk(static_cast<std::size_t>(rows) * spatial);
    const bf16::TransposedGeometry transposed{
        in_, input.shape().h, input.shape().w, out_, g.height, g.width, k_, stride_, pad_};
    if (precision == Precision::Bf16 && bf16::transposesImplicitly(transposed)) {
        const std::uint32_t* filters =
            packedFilters_
                .words([&](bf16::WordBuffer& words) {
                    bf16::packTransposedFilters(weight_.data(), transposed, words);
                    return 0;  // the phases' pairs follow from the geometry
                })
                .data();
        const bool relu = activation == Activation::Relu;
        forEachChunk(n, chunk, [&](int first, int count) {
            float* target = output.data() + first * outputItem;
            bf16::convolveTransposed(input.data() + first * inputItem, count, transposed, filters,
                                     bias_.data(), relu, target);
            if (!relu) {
                activate(activation, target, target, count * outputItem);
            }
        });
        return;
    }
    // Packed here, before the chunks run concurrently.
    const std::uint32_t* packedWeight =
        precision == Precision::Bf16
            ? packedWeight_
                  .words([&](bf16::WordBuffer& words) {
                      return bf16::packRows(weight_.data(), rows, true, rows, in_, words);
                  })
                  .data()
            : nullptr;
    forEachChunk(n, chunk, [&](int first, int count) {
        // Per-thread scratch: chunks run concurrently on the pool's threads.
        static thread_local FloatBuffer channelMajor, cols;
        static thread_local bf16::WordBuffer packedInput;
        const int columns = count * spatial;
        channelMajor.resize(static_cast<std::size_t>(in_) * columns);
        batchToChannelMajor(input.data() + first * inputItem, count, in_, spatial,
                            channelMajor.data());
        // cols (Cout·K·K × count·spatial) = Wᵀ (Cout·K·K × Cin) · X (Cin × count·spatial)
        cols.resize(static_cast<std::size_t>(rows) * columns);
        if (packedWeight != nullptr) {
            bf16::packPanels(channelMajor.data(), columns, false, in_, columns, packedInput);
            bf16::multiply(rows, columns, packedWeight_.pairs(), packedWeight, packedInput.data(),
                           0.0f, cols.data(), columns);
        } else {
            gemm(true, false, rows, columns, in_, 1.0f, weight_.data(), rows, channelMajor.data(),
                 columns, 0.0f, cols.data(), columns);
        }
        col2imBiased(cols.data(), count, g, bias_.data(), activation,
                     output.data() + first * outputItem);
    });
}

void ConvTranspose2d::backward(const Tensor& input, const Tensor& /*output*/,
                               const Tensor& gradOutput, Tensor& gradInput) {
    packedWeight_.markStale();  // an optimiser step follows
    packedFilters_.markStale();
    const ConvGeometry g = geometry(input.shape());
    const int n = input.shape().n;
    const int spatial = input.shape().h * input.shape().w;
    const int columns = n * spatial;
    const int rows = out_ * k_ * k_;
    const std::size_t map = static_cast<std::size_t>(g.height) * g.width;
    for (int c = 0; c < out_; ++c) {
        double sum = 0;
        for (int i = 0; i < n; ++i) {
            const float* values =
                gradOutput.data() + (static_cast<std::size_t>(i) * out_ + c) * map;
            for (std::size_t j = 0; j < map; ++j) {
                sum += values[j];
            }
        }
        biasGrad_[static_cast<std::size_t>(c)] += static_cast<float>(sum);
    }
    // G (Cout·K·K × N·spatial) = im2col of dY over the forward-convolution geometry.
    cols_.resize(static_cast<std::size_t>(rows) * columns);
    im2col(gradOutput.data(), n, g, cols_.data());
    channelMajor_.resize(static_cast<std::size_t>(in_) * columns);
    batchToChannelMajor(input.data(), n, in_, spatial, channelMajor_.data());
    // dW (Cin × Cout·K·K) += X · Gᵀ
    gemm(false, true, in_, rows, columns, 1.0f, channelMajor_.data(), columns, cols_.data(),
         columns, 1.0f, weightGrad_.data(), rows);
    // dX (Cin × N·spatial) = W · G
    gemm(false, false, in_, columns, rows, 1.0f, weight_.data(), rows, cols_.data(), columns, 0.0f,
         channelMajor_.data(), columns);
    gradInput.resize(input.shape());
    channelMajorToBatch(channelMajor_.data(), n, in_, spatial, gradInput.data());
}

std::vector<Parameter> ConvTranspose2d::parameters() {
    packedWeight_.markStale();  // the caller may write the weights
    packedFilters_.markStale();
    return {{"weight", {in_, out_, k_, k_}, &weight_, &weightGrad_},
            {"bias", {1, out_, 1, 1}, &bias_, &biasGrad_}};
}

}  // namespace calligraphy::nn
