// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <stdexcept>

#include "nn/bf16_gemm.h"

namespace calligraphy::nn::bf16 {

/// A layer's weight matrix as a packed bf16 operand, packed at the first bf16 pass after the
/// weights may have changed. A layer marks it stale wherever it hands out its weights for
/// writing (parameters(): optimisers, model loading) or computes their gradients (backward():
/// an optimiser step follows), so training interleaved with inference never reads old weights.
class PackedWeights {
  public:
    void markStale() { stale_ = true; }

    /// The packed words, repacked first where stale by `pack(words)`, which returns the pairs
    /// per row (packRows) or the pairs of the panels (packPanels).
    template <typename Pack>
    const WordBuffer& words(Pack pack) {
        if (!cpuSupported()) {
            throw std::logic_error("bf16 inference on a CPU without AVX512_BF16");
        }
        if (stale_) {
            pairs_ = pack(words_);
            stale_ = false;
        }
        return words_;
    }
    int pairs() const { return pairs_; }

  private:
    WordBuffer words_;
    int pairs_ = 0;
    bool stale_ = true;
};

}  // namespace calligraphy::nn::bf16
