// SPDX-License-Identifier: Apache-2.0
#include "nn/tensor.h"

#include <algorithm>
#include <stdexcept>

namespace calligraphy::nn {

std::string Shape::str() const {
    return std::to_string(n) + "×" + std::to_string(c) + "×" + std::to_string(h) + "×" +
           std::to_string(w);
}

void Tensor::resize(const Shape& shape) {
    shape_ = shape;
    data_.resize(shape.size());
}

void Tensor::reshape(const Shape& shape) {
    if (shape.size() != shape_.size()) {
        throw std::logic_error("Tensor::reshape: " + shape_.str() + " cannot become " +
                               shape.str());
    }
    shape_ = shape;
}

void Tensor::fill(float value) {
    std::fill(data_.begin(), data_.end(), value);
}

}  // namespace calligraphy::nn
