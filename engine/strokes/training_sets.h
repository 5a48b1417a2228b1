// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "core/gray_image.h"
#include "strokes/augmentation.h"
#include "strokes/normalization.h"
#include "strokes/stroke_dataset.h"

namespace calligraphy {

/// One image of a training or test set: a real stroke, possibly augmented.
struct SampleSpec {
    StrokeRef source;
    std::optional<Augmentation> augmentation;  ///< only ever set for training samples
};

/// The paper's set sizes (§4.1: 500 images per class) and our test set size.
struct SelectionOptions {
    std::size_t trainSize = 500;
    std::size_t testSize = 100;
    std::uint64_t seed = 20190610;  ///< the fixed seed of the shipped sets (the paper's date)
};

/// What one class's sets are made of.
struct ClassSelection {
    StrokeClass stroke = StrokeClass::Heng;
    std::size_t availableTrain = 0;  ///< real strokes on the training side of the split
    std::size_t availableTest = 0;   ///< real strokes on the test side
    std::vector<SampleSpec> train;   ///< real ones first (in dataset order), then augmented
    std::vector<SampleSpec> test;    ///< real strokes only, dataset order

    std::size_t realTrainCount() const;
    std::size_t augmentedTrainCount() const;
};

/// The fewest real training-side strokes a class or type is learned from (the stroke-type
/// classifier's minimum for a label too): below it, augmented copies of a handful of strokes
/// would only teach the evaluator those few.
inline constexpr std::size_t kMinimumLearningStrokes = 20;

/// Whether the dataset has enough real strokes of a type to learn it (kMinimumLearningStrokes).
bool isLearnable(const StrokeDataset& dataset, StrokeClass stroke);
/// InputError unless isLearnable: naming the type, its count and the class that stands in.
void requireLearnable(const StrokeDataset& dataset, StrokeClass stroke);
/// The types the dataset can learn, the nine classes first, in the table's order.
std::vector<StrokeClass> learnableStrokeTypes(const StrokeDataset& dataset);

/// Chooses a class's training and test samples, deterministically for a seed:
///  - training: `trainSize` real strokes drawn without replacement from the training side when
///    there are enough; otherwise every real one plus augmented copies of uniformly drawn real
///    training strokes (drawAugmentation) up to `trainSize`;
///  - test: up to `testSize` real strokes drawn from the test side, never augmented.
/// No test character ever contributes to training (the split is by character). InputError for a
/// type too rare to learn (requireLearnable).
ClassSelection selectClassSamples(const StrokeDataset& dataset, StrokeClass stroke,
                                  const SelectionOptions& options = {});

/// Renders one sample as it is scored (28×28 by default).
GrayImage renderSample(const StrokeDataset& dataset, const SampleSpec& sample,
                       const NormalizationSpec& spec = {});

/// Renders many samples on all cores; the result does not depend on the thread count.
std::vector<GrayImage> renderSamples(const StrokeDataset& dataset,
                                     const std::vector<SampleSpec>& samples,
                                     const NormalizationSpec& spec = {});

}  // namespace calligraphy
