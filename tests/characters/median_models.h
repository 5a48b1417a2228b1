// SPDX-License-Identifier: Apache-2.0
#pragma once

// Models for the composition tests without learning: each class's "learned" model is one real
// training stroke of it, its median resampled to six points at an even pressure, with small
// spreads — a stroke of the right shape and direction, as a well-learnt model would be. With
// `own`, a class the character `own` has takes its stroke from there (a perfect model of it).

#include "characters/character_composition.h"
#include "characters/character_models.h"
#include "learning/stroke_type_training.h"
#include "strokes/stroke_dataset.h"

namespace calligraphy::testing {

inline CharacterModels medianModels(const StrokeDataset& dataset, const char* own = nullptr) {
    CharacterModels models;
    models.run = "median-models";
    for (const StrokeClassInfo& info : strokeClassTable()) {
        StrokeRef ref = dataset.strokesOf(info.stroke, Split::Train).front();
        if (own != nullptr) {
            const std::uint32_t c = *dataset.findCharacter(own);
            for (std::uint16_t s = 0; s < dataset.characters()[c].strokes.size(); ++s) {
                if (dataset.stroke({c, s}).stroke == info.stroke) {
                    ref = {c, s};
                }
            }
        }
        LearnedModel learned;
        learned.stroke = info.stroke;
        learned.order = PointOrder::AsGiven;
        learned.model.mean = trajectoryAlongMedian(dataset.stroke(ref).median, 6, 2.0).points;
        learned.model.spread.assign(6, TrajectoryPoint{0.01, 0.01, 0.2});
        models.byType[static_cast<std::size_t>(info.stroke)] = learned;
    }
    return models;
}

// Composition by the rigid fit alone (no following of the glyph's median): what the refinement
// tests start from, so that the refinement has the outline left to fill.
inline CompositionSettings rigidComposition() {
    CompositionSettings settings;
    settings.placement.followMedian = 0;
    return settings;
}

}  // namespace calligraphy::testing
