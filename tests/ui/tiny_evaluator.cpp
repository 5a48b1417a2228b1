// SPDX-License-Identifier: Apache-2.0
#include "tiny_evaluator.h"

#include <map>
#include <vector>

#include "evaluation/evaluator_training.h"
#include "evaluation/model_file.h"
#include "strokes/dataset_file.h"
#include "strokes/training_sets.h"

namespace calligraphy::ui::test {

StrokeEvaluator tinyEvaluator(StrokeClass stroke) {
    static std::map<StrokeClass, std::vector<std::uint8_t>> made;
    auto found = made.find(stroke);
    if (found == made.end()) {
        SelectionOptions selection;
        selection.trainSize = 20;
        const std::vector<GrayImage> images = renderSamples(
            defaultDataset(), selectClassSamples(defaultDataset(), stroke, selection).train);
        StrokeEvaluator evaluator(stroke);
        TrainingOptions options;
        options.maxEpochs = 1;
        trainEvaluator(evaluator, images, options);
        found = made.emplace(stroke, encodeEvaluator(evaluator)).first;
    }
    return decodeEvaluator(found->second, "tiny evaluator");
}

}  // namespace calligraphy::ui::test
