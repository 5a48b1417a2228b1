// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "characters/character_models.h"
#include "characters/stroke_placement.h"
#include "strokes/stroke_dataset.h"

namespace calligraphy {

/// Which stroke of its model each placed stroke is: "neat" its mean, "varied" a sample of it
/// (Eq. 13) drawn from the seed, the character and the stroke's number, so the same seed gives
/// the same text and each stroke of it varies on its own.
enum class CompositionStyle { Neat, Varied };
const char* compositionStyleName(CompositionStyle style);  ///< "neat" / "varied"
/// InputError naming the value and the two choices.
CompositionStyle compositionStyleFromName(const std::string& name);

struct CompositionSettings {
    CompositionStyle style = CompositionStyle::Neat;
    std::uint64_t seed = 1;
    PlacementSettings placement;
};

/// One stroke of a composed character.
struct ComposedStroke {
    std::size_t type = 0;     ///< into strokeTypeTable()
    StrokeClass writtenBy{};  ///< whose model was placed
    PlacedTrajectory placed;
};

/// A character's strokes in the data's stroke order, each its type's model placed on it.
struct ComposedCharacter {
    std::uint32_t character = 0;  ///< index into the dataset
    char32_t codepoint = 0;
    std::vector<ComposedStroke> strokes;
};

/// The model stroke of one class in writing order: its means, or a seeded sample (as above).
std::vector<TrajectoryPoint> modelStroke(const LearnedModel& model, CompositionStyle style,
                                         std::uint64_t seed);

/// Composes a character of the dataset (see placeStroke). `setup` is the character writing
/// set-up (characterWritingSetup), whose brush and box turn widths into pressures. InputError
/// when a stroke's class has no model in `models` (naming it) or its cnchar name has no type.
ComposedCharacter composeCharacter(const StrokeDataset& dataset, std::uint32_t character,
                                   const CharacterModels& models, const WritingSetup& setup,
                                   const CompositionSettings& settings = {});

}  // namespace calligraphy
