// SPDX-License-Identifier: Apache-2.0
#include "characters/character_composition.h"

#include "characters/stroke_types.h"
#include "core/errors.h"
#include "core/random.h"

namespace calligraphy {

namespace {
const std::vector<double> kStandInPrefixes{0.6, 0.7, 0.8, 0.9, 1.0};
}  // namespace

const char* compositionStyleName(CompositionStyle style) {
    return style == CompositionStyle::Neat ? "neat" : "varied";
}

CompositionStyle compositionStyleFromName(const std::string& name) {
    if (name == "neat") {
        return CompositionStyle::Neat;
    }
    if (name == "varied") {
        return CompositionStyle::Varied;
    }
    throw InputError("style \"" + name +
                     "\": must be neat (each model's mean) or varied (a sample)");
}

std::vector<TrajectoryPoint> modelStroke(const LearnedModel& model, CompositionStyle style,
                                         std::uint64_t seed) {
    if (style == CompositionStyle::Neat) {
        return orderedPoints(meanTrajectory(model));
    }
    Random random(seed);
    return orderedPoints(sampleTrajectory(model.model, model.order, random));
}

ComposedCharacter composeCharacter(const StrokeDataset& dataset, std::uint32_t character,
                                   const CharacterModels& models, const WritingSetup& setup,
                                   const CompositionSettings& settings) {
    const CharacterRecord& record = dataset.characters().at(character);
    ComposedCharacter composed;
    composed.character = character;
    composed.codepoint = record.codepoint;
    for (std::uint16_t s = 0; s < record.strokes.size(); ++s) {
        ComposedStroke stroke;
        stroke.type = strokeTypeOf(dataset, {character, s});
        stroke.writtenBy = models.writerOf(static_cast<StrokeClass>(stroke.type));
        // One stream per (seed, character, stroke): composing one character never shifts
        // another's samples.
        const std::uint64_t strokeSeed =
            mix64(settings.seed ^ mix64((static_cast<std::uint64_t>(record.codepoint) << 16) | s));
        const std::vector<TrajectoryPoint> model =
            modelStroke(models.model(stroke.writtenBy), settings.style, strokeSeed);
        PlacementSettings placement = settings.placement;
        if (static_cast<std::size_t>(stroke.writtenBy) != stroke.type &&
            placement.prefixes.size() == 1) {
            // A stand-in class may have more to it than the type (a hook the type lacks).
            placement.prefixes = kStandInPrefixes;
        }
        stroke.placed = placeStroke(model, strokeWidthProfile(record.strokes[s]), setup, placement);
        composed.strokes.push_back(std::move(stroke));
    }
    return composed;
}

}  // namespace calligraphy
