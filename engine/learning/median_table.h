// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstddef>
#include <vector>

#include "learning/stroke_priors.h"

namespace calligraphy {

/// A class's real medians' shapes laid out point by point (point i of every median side by
/// side), so that directionAgreement compares a written path with eight medians at once. The
/// class fitness asks it for every sample it scores — 120 medians, 2 × 16 distances each — and
/// on one median at a time that was 2 % of a generation. The same sums in the same order as a
/// median at a time, so the same result to the bit (tested).
class MedianTable {
  public:
    MedianTable() = default;
    explicit MedianTable(const std::vector<PathShape>& medians);

    std::size_t size() const { return count_; }

    /// The fraction of the medians that `shape` (kShapePoints points) follows better forwards
    /// than backwards: the summed point distances, point i to median point i against point i to
    /// median point kShapePoints − 1 − i; a tie counts as forwards. 1 without medians.
    double directionAgreement(const PathShape& shape) const;

  private:
    std::size_t count_ = 0;
    std::size_t stride_ = 0;     ///< medians per point, padded to whole vectors
    std::vector<double> x_, y_;  ///< [point · stride_ + median]; padding holds zeros
};

}  // namespace calligraphy
