// SPDX-License-Identifier: Apache-2.0
#include "strokes/dataset_checks.h"

#include "strokes/training_sets.h"

#include "core/errors.h"

namespace calligraphy {

void requireClassStrokes(const StrokeDataset& dataset, const std::vector<StrokeClass>& classes,
                         const std::string& source) {
    for (const StrokeClass stroke : classes) {
        if (!isPaperClass(stroke)) {
            requireLearnable(dataset, stroke);  // a rare type: say what writes it instead
        }
        const StrokeClassInfo& info = strokeClassInfo(stroke);
        for (const Split split : {Split::Train, Split::Test}) {
            if (dataset.strokesOf(stroke, split).empty()) {
                throw InputError("dataset " + source + " has no " +
                                 (split == Split::Train ? "training" : "test") +
                                 " strokes of class '" + std::string(info.id) +
                                 "': nothing to train, export or verify for it");
            }
        }
    }
}

std::string outlineProvenance(const StrokeDataset& dataset) {
    const auto found = dataset.provenance().find("npm:hanzi-writer-data");
    return found == dataset.provenance().end() ? "provenance unknown" : found->second;
}

}  // namespace calligraphy
