// SPDX-License-Identifier: Apache-2.0
#pragma once

// A character's refinement (stroke_refinement.h) as data: what refining it changed, so that the
// search — nearly all of a refined character's cost — can run in another process
// (calligraphy-mpi's ranks) and the character be written and measured where its text is put
// together, with the same ink as if it had been refined there.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "characters/character_composition.h"
#include "characters/stroke_refinement.h"

namespace calligraphy {

struct RefinedCharacter {
    std::vector<PlacedTrajectory> strokes;     ///< each stroke's placement as refined
    std::vector<StrokeRefinement> refinement;  ///< what refining each stroke did
};

/// By the characters' dataset indices.
using RefinedCharacters = std::map<std::uint32_t, RefinedCharacter>;

/// Composes character `character` and refines it (refineCharacter); deterministic in its
/// arguments alone, whichever process runs it.
RefinedCharacter refineComposedCharacter(const StrokeDataset& dataset, std::uint32_t character,
                                         const CharacterModels& models, const WritingSetup& setup,
                                         const CompositionSettings& composition,
                                         const RefinementSettings& refinement);

/// Puts a refinement computed elsewhere into `composed` (one entry per stroke) and returns what
/// refining did; InputError when its stroke count is not the character's.
std::vector<StrokeRefinement> applyRefinement(const RefinedCharacter& refined,
                                              ComposedCharacter& composed);

/// As bytes and back, every double bit for bit. The decoder throws InputError naming `source`
/// for bytes the encoder did not make.
std::string encodeRefinedCharacters(const RefinedCharacters& characters);
RefinedCharacters decodeRefinedCharacters(const std::string& bytes, const std::string& source);

}  // namespace calligraphy
