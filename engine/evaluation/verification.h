// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <array>
#include <vector>

#include "evaluation/graded_strokes.h"
#include "evaluation/stroke_evaluator.h"

namespace calligraphy {

/// The paper's §4.2 functional verification of one class's evaluator (Fig. 6): the scores of
/// graded test strokes and how well they follow the grade.
struct ClassVerification {
    StrokeClass stroke = StrokeClass::Heng;
    std::vector<GradedStroke> strokes;
    std::vector<double> scores;                  ///< one per stroke
    std::array<std::vector<double>, 3> byGrade;  ///< scores indexed by Grade
    std::array<double, 3> medians{};             ///< median score per grade
    double aucGoodVsPoor = 0;                    ///< 1 = every good stroke above every poor one
    double spearman = 0;                         ///< ρ between score and grade (0, 1, 2)

    /// The target: medians rise poor < acceptable < good and AUC ≥ 0.95.
    bool meetsTarget() const;
};

/// Scores the graded strokes of the evaluator's class (makeGradedStrokes) and summarises.
ClassVerification verifyEvaluator(StrokeEvaluator& evaluator, const StrokeDataset& dataset,
                                  std::uint64_t seed = 20190610);

}  // namespace calligraphy
