// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <array>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <vector>

#include "evaluation/stroke_evaluator.h"
#include "evaluation/stroke_type_classifier.h"
#include "strokes/stroke_dataset.h"

namespace calligraphy::grading {

/// The trained models a brushwork grade uses, and the real strokes it is measured against:
///  - the evaluator of each stroke type the folder has (MODELS/<class>.cae, Eq. 10);
///  - the stroke-type classifier (MODELS/stroke-types.cls), when there is one;
///  - per type, the Eq. 10 scores of the type's real test-split strokes (the test set of
///    selectClassSamples, up to 100, which no evaluator trained on), worked out the first time
///    the type is graded and kept: what a score's percentile is taken among;
///  - per type, the scores of the same strokes' medians written with the robot's kinematic
///    brush as a student's stroke is (pen pressure 0.5, a point every 10 font units; see
///    BrushworkSettings): brush against brush, the yardstick the verdict uses, since the
///    brush's even width scores below the font's outlines whoever holds it.
/// Not thread-safe (the networks keep their activations): one per thread.
class GradingModels {
  public:
    GradingModels() = default;
    /// Takes the evaluators and the classifier as they are; `dataset` must outlive this.
    GradingModels(const StrokeDataset& dataset, std::vector<StrokeEvaluator> evaluators,
                  std::optional<StrokeTypeClassifier> classifier);

    /// Every MODELS/<id>.cae of the type table and MODELS/stroke-types.cls that exist.
    /// InputError naming the folder when it holds neither, or naming a file that does not load.
    static GradingModels loadFolder(const StrokeDataset& dataset,
                                    const std::filesystem::path& folder);

    StrokeEvaluator* evaluator(StrokeClass type);
    StrokeTypeClassifier* classifier() { return classifier_ ? &*classifier_ : nullptr; }
    /// The types with an evaluator, in the table's order.
    std::vector<StrokeClass> evaluatedTypes() const;

    /// The sorted scores of the type's real test strokes under its evaluator; empty without
    /// an evaluator or test strokes.
    const std::vector<double>& referenceScores(StrokeClass type);
    /// The sorted scores of the same strokes' medians written with the brush (see above).
    const std::vector<double>& brushReferenceScores(StrokeClass type);

  private:
    const StrokeDataset* dataset_ = nullptr;
    std::map<StrokeClass, StrokeEvaluator> evaluators_;
    std::optional<StrokeTypeClassifier> classifier_;
    std::map<StrokeClass, std::vector<double>> references_, brushReferences_;
};

/// The percentage (0–100) of `sorted` at or below `value` (ties count half): where a score
/// stands among the real strokes'. 0 for an empty list.
double percentileAmong(const std::vector<double>& sorted, double value);

}  // namespace calligraphy::grading
