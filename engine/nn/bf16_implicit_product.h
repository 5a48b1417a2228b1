// SPDX-License-Identifier: Apache-2.0
#pragma once

// The machinery of the implicit bf16 products (bf16_convolution.h): images rounded into a
// padded copy with a word per channel pair, and the kernel that broadcasts an output
// position's runs of pairs from it against packed filters and stores its tile into NCHW.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

namespace calligraphy::nn::bf16::implicit {

/// The padded copy of one image: row y holds C/2 lines of `width` words, line c/2 the pairs
/// (c, c + 1) of input row y − border (zero outside the input).
struct PaddedLayout {
    int channels = 0, height = 0, width = 0;
    int border = 0;  ///< input (0, 0) is at padded (border, border)

    int pairs() const { return channels / 2; }
    std::size_t words() const {
        return static_cast<std::size_t>(height) * static_cast<std::size_t>(pairs()) *
               static_cast<std::size_t>(width);
    }
    /// The word of channel pair `pair` at padded (y, x).
    std::size_t at(int y, int pair, int x) const {
        return (static_cast<std::size_t>(y) * static_cast<std::size_t>(pairs()) +
                static_cast<std::size_t>(pair)) *
                   static_cast<std::size_t>(width) +
               static_cast<std::size_t>(x);
    }
};

/// Rounds `batch` NCHW images (layout.channels × inHeight × inWidth) into padded copies, one
/// after another in the calling thread's buffer, valid until its next call.
const std::uint32_t* padImages(const float* input, int batch, int inHeight, int inWidth,
                               const PaddedLayout& layout);

/// One product: for each output position, Σ over segments s and pairs p of the word at
/// start + segmentStart[s] + p·pairStride times the filters' panel words, then + bias, ReLU.
struct Product {
    std::vector<int> segmentStart;           ///< word offsets from a position's start
    int segmentPairs = 0;                    ///< pairs per segment
    int pairStride = 0;                      ///< words between a segment's pairs
    const std::uint32_t* filters = nullptr;  ///< pair panels, segments·segmentPairs pairs
    int outputs = 0;                         ///< output channels (the panels' columns)
    int outputStride = 0;                    ///< floats between output channels
    const float* bias = nullptr;
    bool relu = false;
};

/// Position i's padded start and the address of its first output channel.
using PositionAt = std::function<void(int i, const std::uint32_t*& start, float*& output)>;

/// The product over positions 0 … positions − 1, on the engine's threads (a fixed cut).
void run(const Product& product, int positions, const PositionAt& at);

}  // namespace calligraphy::nn::bf16::implicit
