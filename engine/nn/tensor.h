// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "nn/large_buffer.h"

namespace calligraphy::nn {

/// The shape of a batch of feature maps, NCHW: batch, channels, height, width. A vector of
/// features is {n, features, 1, 1}.
struct Shape {
    int n = 0, c = 0, h = 0, w = 0;

    std::size_t size() const {
        return static_cast<std::size_t>(n) * static_cast<std::size_t>(c) *
               static_cast<std::size_t>(h) * static_cast<std::size_t>(w);
    }
    /// Elements of one batch item (c·h·w).
    std::size_t itemSize() const {
        return static_cast<std::size_t>(c) * static_cast<std::size_t>(h) *
               static_cast<std::size_t>(w);
    }
    Shape withBatch(int batch) const { return {batch, c, h, w}; }
    bool operator==(const Shape& o) const { return n == o.n && c == o.c && h == o.h && w == o.w; }
    bool operator!=(const Shape& o) const { return !(*this == o); }
    std::string str() const;  ///< "n×c×h×w"
};

/// A dense float32 tensor in NCHW order (the layout of PyTorch and of the paper's Table 1).
class Tensor {
  public:
    Tensor() = default;
    explicit Tensor(const Shape& shape, float fill = 0.0f)
        : shape_(shape), data_(shape.size(), fill) {}

    const Shape& shape() const { return shape_; }
    /// Changes the shape, keeping the allocation when it is large enough (no zeroing).
    void resize(const Shape& shape);
    /// Reinterprets the same elements with another shape of equal size.
    void reshape(const Shape& shape);

    float* data() { return data_.data(); }
    const float* data() const { return data_.data(); }
    float* item(int index) {
        return data_.data() + static_cast<std::size_t>(index) * shape_.itemSize();
    }
    const float* item(int index) const {
        return data_.data() + static_cast<std::size_t>(index) * shape_.itemSize();
    }
    std::size_t size() const { return shape_.size(); }
    float& operator[](std::size_t i) { return data_[i]; }
    float operator[](std::size_t i) const { return data_[i]; }
    void fill(float value);
    FloatBuffer& values() { return data_; }
    const FloatBuffer& values() const { return data_; }

  private:
    Shape shape_;
    FloatBuffer data_;
};

}  // namespace calligraphy::nn
