// SPDX-License-Identifier: Apache-2.0
#include "evaluation/verification.h"

#include "core/statistics.h"

namespace calligraphy {

bool ClassVerification::meetsTarget() const {
    return medians[0] < medians[1] && medians[1] < medians[2] && aucGoodVsPoor >= 0.95;
}

ClassVerification verifyEvaluator(StrokeEvaluator& evaluator, const StrokeDataset& dataset,
                                  std::uint64_t seed) {
    ClassVerification result;
    result.stroke = evaluator.strokeClass();
    result.strokes = makeGradedStrokes(dataset, result.stroke, seed);
    std::vector<GrayImage> images;
    std::vector<double> grades;
    for (const GradedStroke& stroke : result.strokes) {
        images.push_back(stroke.image);
        grades.push_back(static_cast<double>(stroke.grade));
    }
    result.scores = evaluator.score(images);
    for (std::size_t i = 0; i < result.scores.size(); ++i) {
        result.byGrade[static_cast<std::size_t>(result.strokes[i].grade)].push_back(
            result.scores[i]);
    }
    for (std::size_t g = 0; g < 3; ++g) {
        result.medians[g] = median(result.byGrade[g]);
    }
    result.aucGoodVsPoor = rocAuc(result.byGrade[static_cast<std::size_t>(Grade::Good)],
                                  result.byGrade[static_cast<std::size_t>(Grade::Poor)]);
    result.spearman = spearmanRho(result.scores, grades);
    return result;
}

}  // namespace calligraphy
