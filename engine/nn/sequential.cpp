// SPDX-License-Identifier: Apache-2.0
#include "nn/sequential.h"

#include <stdexcept>

namespace calligraphy::nn {

void Sequential::add(LayerPtr layer) {
    layers_.push_back(std::move(layer));
}

const Tensor& Sequential::forward(const Tensor& input) {
    activations_.resize(layers_.size() + 1);
    activations_[0] = input;
    for (std::size_t i = 0; i < layers_.size(); ++i) {
        layers_[i]->forward(activations_[i], activations_[i + 1]);
    }
    return activations_.back();
}

const Tensor& Sequential::infer(const Tensor& input, Precision precision) {
    // One output buffer per layer that needs one, kept between calls: a buffer shared by
    // layers of different sizes would be re-grown — and zero-filled — at every layer.
    inference_.resize(layers_.size());
    Tensor* latest = nullptr;  // our latest output; until there is one, the caller's input
    for (std::size_t i = 0; i < layers_.size(); ++i) {
        if (latest != nullptr && layers_[i]->worksInPlace()) {
            layers_[i]->forwardInPlace(*latest);
            continue;
        }
        // An activation after a layer is applied by that layer as it stores its output.
        const Activation next =
            i + 1 < layers_.size() ? layers_[i + 1]->activation() : Activation::None;
        layers_[i]->inferActivated(latest != nullptr ? *latest : input, inference_[i], precision,
                                   next);
        latest = &inference_[i];
        if (next != Activation::None) {
            ++i;
        }
    }
    return latest != nullptr ? *latest : input;
}

const Tensor& Sequential::backward(const Tensor& gradOutput) {
    if (activations_.size() != layers_.size() + 1 ||
        gradOutput.shape() != activations_.back().shape()) {
        throw std::logic_error("Sequential::backward: needs a forward() of the same batch first");
    }
    gradient_ = gradOutput;
    for (std::size_t i = layers_.size(); i-- > 0;) {
        layers_[i]->backward(activations_[i], activations_[i + 1], gradient_, gradientScratch_);
        std::swap(gradient_, gradientScratch_);
    }
    return gradient_;
}

void Sequential::zeroGradients() {
    for (Parameter& parameter : parameters()) {
        std::fill(parameter.gradient->begin(), parameter.gradient->end(), 0.0f);
    }
}

std::vector<Parameter> Sequential::parameters() {
    std::vector<Parameter> all;
    for (LayerPtr& layer : layers_) {
        for (Parameter& parameter : layer->parameters()) {
            all.push_back(parameter);
        }
    }
    return all;
}

std::size_t Sequential::parameterCount() {
    std::size_t count = 0;
    for (const Parameter& parameter : parameters()) {
        count += parameter.value->size();
    }
    return count;
}

std::vector<std::string> Sequential::architecture() const {
    std::vector<std::string> lines;
    for (const LayerPtr& layer : layers_) {
        lines.push_back(layer->describe());
    }
    return lines;
}

Shape Sequential::outputShape(const Shape& input) const {
    Shape shape = input;
    for (const LayerPtr& layer : layers_) {
        shape = layer->outputShape(shape);
    }
    return shape;
}

}  // namespace calligraphy::nn
