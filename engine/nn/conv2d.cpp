// SPDX-License-Identifier: Apache-2.0
#include "nn/conv2d.h"

#include <stdexcept>

#include "nn/batch_chunks.h"
#include "nn/bf16_convolution.h"
#include "nn/gemm.h"

namespace calligraphy::nn {

Conv2d::Conv2d(int inChannels, int outChannels, int kernel, int stride, int pad)
    : in_(inChannels), out_(outChannels), k_(kernel), stride_(stride), pad_(pad) {
    if (in_ <= 0 || out_ <= 0 || k_ <= 0 || stride_ <= 0 || pad_ < 0) {
        throw std::invalid_argument("Conv2d: channels, kernel and stride must be positive");
    }
    const std::size_t weights = static_cast<std::size_t>(out_) * in_ * k_ * k_;
    weight_.assign(weights, 0.0f);
    weightGrad_.assign(weights, 0.0f);
    bias_.assign(static_cast<std::size_t>(out_), 0.0f);
    biasGrad_.assign(static_cast<std::size_t>(out_), 0.0f);
}

std::string Conv2d::describe() const {
    return "conv2d " + std::to_string(in_) + "->" + std::to_string(out_) + " k" +
           std::to_string(k_) + " s" + std::to_string(stride_) + " p" + std::to_string(pad_);
}

ConvGeometry Conv2d::geometry(const Shape& input) const {
    const int outH = (input.h + 2 * pad_ - k_) / stride_ + 1;
    const int outW = (input.w + 2 * pad_ - k_) / stride_ + 1;
    if (input.c != in_ || outH <= 0 || outW <= 0) {
        throw std::invalid_argument(describe() + ": cannot take input " + input.str());
    }
    return {in_, input.h, input.w, k_, stride_, pad_, outH, outW};
}

Shape Conv2d::outputShape(const Shape& input) const {
    const ConvGeometry g = geometry(input);
    return {input.n, out_, g.outHeight, g.outWidth};
}

void Conv2d::forward(const Tensor& input, Tensor& output) {
    run(input, output, Precision::Fp32, Activation::None);
}

void Conv2d::infer(const Tensor& input, Tensor& output, Precision precision) {
    run(input, output, precision, Activation::None);
}

void Conv2d::inferActivated(const Tensor& input, Tensor& output, Precision precision,
                            Activation activation) {
    run(input, output, precision, activation);
}

void Conv2d::run(const Tensor& input, Tensor& output, Precision precision, Activation activation) {
    const ConvGeometry g = geometry(input.shape());
    const int n = input.shape().n;
    const int spatial = g.outHeight * g.outWidth;
    const int rows = in_ * k_ * k_;
    output.resize(outputShape(input.shape()));
    const std::size_t inputItem = input.shape().itemSize(), outputItem = output.shape().itemSize();
    const int chunk = imagesPerChunk(static_cast<std::size_t>(rows) * spatial);
    if (precision == Precision::Bf16 && bf16::convolvesImplicitly(g)) {
        runImplicit(input, output, g, activation);
        return;
    }
    // Packed here, before the chunks run concurrently.
    const std::uint32_t* packedWeight =
        precision == Precision::Bf16
            ? packedWeight_
                  .words([&](bf16::WordBuffer& words) {
                      return bf16::packRows(weight_.data(), rows, false, out_, rows, words);
                  })
                  .data()
            : nullptr;
    forEachChunk(n, chunk, [&](int first, int count) {
        // Per-thread scratch: chunks run concurrently on the pool's threads.
        static thread_local FloatBuffer cols, product;
        static thread_local bf16::WordBuffer packedCols;
        const int columns = count * spatial;
        cols.resize(static_cast<std::size_t>(rows) * columns);
        im2col(input.data() + first * inputItem, count, g, cols.data());
        float* target = output.data() + first * outputItem;
        if (packedWeight != nullptr) {
            // Straight into the batch's layout, bias and ReLU on the way (one run per image).
            bf16::ProductStore store;
            store.c = target;
            store.ldc = spatial;
            store.rowBias = bias_.data();
            store.relu = activation == Activation::Relu;
            store.run = spatial;
            store.runStride = static_cast<std::ptrdiff_t>(outputItem);
            bf16::packPanels(cols.data(), columns, false, rows, columns, packedCols);
            bf16::multiply(out_, columns, packedWeight_.pairs(), packedWeight, packedCols.data(),
                           store);
            if (!store.relu) {
                activate(activation, target, target, count * outputItem);
            }
            return;
        }
        // product (F × count·spatial) = W (F × C·K·K) · cols, starting from the bias.
        product.resize(static_cast<std::size_t>(out_) * columns);
        for (int f = 0; f < out_; ++f) {
            std::fill_n(product.data() + static_cast<std::size_t>(f) * columns, columns,
                        bias_[static_cast<std::size_t>(f)]);
        }
        gemm(false, false, out_, columns, rows, 1.0f, weight_.data(), rows, cols.data(), columns,
             1.0f, product.data(), columns);
        channelMajorToBatch(product.data(), count, out_, spatial, target);
        activate(activation, target, target, count * outputItem);
    });
}

void Conv2d::runImplicit(const Tensor& input, Tensor& output, const ConvGeometry& g,
                         Activation activation) {
    const std::uint32_t* filters = packedFilters_
                                       .words([&](bf16::WordBuffer& words) {
                                           return bf16::packFilters(weight_.data(), out_, g, words);
                                       })
                                       .data();
    const int n = input.shape().n;
    const std::size_t inputItem = input.shape().itemSize(), outputItem = output.shape().itemSize();
    // Chunks of about the images im2col would unfold at once: their padded copies stay in the
    // core's cache while the product reads them.
    const int chunk =
        imagesPerChunk(static_cast<std::size_t>(in_) * k_ * k_ * g.outHeight * g.outWidth);
    const bool relu = activation == Activation::Relu;
    forEachChunk(n, chunk, [&](int first, int count) {
        float* target = output.data() + first * outputItem;
        bf16::convolve(input.data() + first * inputItem, count, g, out_, filters, bias_.data(),
                       relu, target);
        if (!relu) {
            activate(activation, target, target, count * outputItem);
        }
    });
}

void Conv2d::backward(const Tensor& input, const Tensor& /*output*/, const Tensor& gradOutput,
                      Tensor& gradInput) {
    packedWeight_.markStale();  // an optimiser step follows
    packedFilters_.markStale();
    const ConvGeometry g = geometry(input.shape());
    const int n = input.shape().n;
    const int spatial = g.outHeight * g.outWidth;
    const int rows = in_ * k_ * k_;
    const int columns = n * spatial;
    product_.resize(static_cast<std::size_t>(out_) * columns);
    batchToChannelMajor(gradOutput.data(), n, out_, spatial, product_.data());
    for (int f = 0; f < out_; ++f) {
        const float* row = product_.data() + static_cast<std::size_t>(f) * columns;
        double sum = 0;
        for (int j = 0; j < columns; ++j) {
            sum += row[j];
        }
        biasGrad_[static_cast<std::size_t>(f)] += static_cast<float>(sum);
    }
    cols_.resize(static_cast<std::size_t>(rows) * columns);
    im2col(input.data(), n, g, cols_.data());
    // dW (F × CKK) += dY (F × cols) · colsᵀ
    gemm(false, true, out_, rows, columns, 1.0f, product_.data(), columns, cols_.data(), columns,
         1.0f, weightGrad_.data(), rows);
    // dcols (CKK × cols) = Wᵀ · dY, then folded back onto the input maps.
    gemm(true, false, rows, columns, out_, 1.0f, weight_.data(), rows, product_.data(), columns,
         0.0f, cols_.data(), columns);
    gradInput.resize(input.shape());
    gradInput.fill(0.0f);
    col2im(cols_.data(), n, g, gradInput.data());
}

std::vector<Parameter> Conv2d::parameters() {
    packedWeight_.markStale();  // the caller may write the weights
    packedFilters_.markStale();
    return {{"weight", {out_, in_, k_, k_}, &weight_, &weightGrad_},
            {"bias", {1, out_, 1, 1}, &bias_, &biasGrad_}};
}

}  // namespace calligraphy::nn
