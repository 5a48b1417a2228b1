// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "core/gray_image.h"
#include "strokes/stroke_class.h"
#include "strokes/stroke_dataset.h"

namespace calligraphy {

/// A check of "which stroke is this?" that is independent of the auto-encoders, to catch
/// images that fool the Eq. 10 score without being the stroke: k-nearest neighbours over the
/// nine classes' REAL TEST strokes (which no evaluator trained on).
///
/// Features: the 28×28 image blurred by two 3×3 box passes (tolerates a pixel or two of
/// misalignment and stroke-width differences between brush and font outlines), scaled to unit
/// L2 norm (ink amount does not decide); distance = 1 − cosine. Each class contributes at most
/// `perClass` references (the first in dataset order), so the big classes do not outvote the
/// small ones by sheer numbers. Vote: the majority of the k nearest, ties to the nearest.
///
/// A forced choice among nine would call any scribble some class, so an image also has to be as
/// close to its class as real strokes are: it is unrecognised (no class) when its distance to
/// the nearest reference of the voted class exceeds that class's `rejectQuantile` of the real
/// references' leave-one-out nearest distances within the class.
class StrokeTypeCheck {
  public:
    /// Renders the test strokes of all nine classes from `dataset`.
    explicit StrokeTypeCheck(const StrokeDataset& dataset, std::size_t perClass = 200, int k = 5,
                             double rejectQuantile = 0.98);

    /// The recognised class of each normalised 28×28 image, or none (parallel over images).
    std::vector<std::optional<StrokeClass>> classify(const std::vector<GrayImage>& images) const;
    /// The fraction of `images` recognised as `expected`, in [0, 1].
    double recognitionRate(const std::vector<GrayImage>& images, StrokeClass expected) const;

    std::size_t referenceCount() const { return labels_.size(); }

  private:
    std::vector<std::vector<float>> references_;
    std::vector<StrokeClass> labels_;
    std::array<double, kStrokeClassCount> threshold_{};  ///< per-class rejection distance
    int k_;
};

/// Diversity of a set of images (the paper's Fig. 10–11): the mean over all pairs of the mean
/// absolute pixel difference, in [0, 1]. 0 = all identical.
double meanPairwiseDifference(const std::vector<GrayImage>& images);

}  // namespace calligraphy
