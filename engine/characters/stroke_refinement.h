// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>

#include "characters/character_composition.h"
#include "core/gray_image.h"
#include "strokes/stroke_dataset.h"

namespace calligraphy {

/// The optional per-character refinement (docs/characters.md, "Refinement"): differential evolution
/// over each placed stroke's points and pressures against the glyph's own image of that stroke,
/// seeded by the placement — image-loss trajectory optimisation, as robot painters fit strokes to a
/// target. Off by default: a placed model is the learnt stroke; a refined one is bent towards the
/// font.
struct RefinementSettings {
    bool enabled = false;
    int population = 16;   ///< DE's Np (the placement is one member)
    int generations = 80;  ///< DE generations per stroke (docs/characters.md, "Refinement")
    int pixels = 128;      ///< the em square the IoU is measured in while refining
    /// How far each point may move from its placed position, font units (a stroke is about 60
    /// units wide: up to a stroke's width).
    double reachUnits = 60;
    /// Each point's pressure: between these multiples of its placed pressure.
    double pressureLow = 0.5, pressureHigh = 1.6;
    /// The placed stroke is first resampled to this many points along the path the writer
    /// draws (more freedom than the model's T; 0 keeps the model's points).
    int points = 0;
    std::uint64_t seed = 1;
};

/// What refining one stroke did, both IoUs at settings.pixels.
struct StrokeRefinement {
    double iouBefore = 0, iouAfter = 0;
    int evaluations = 0;
};

/// std::invalid_argument naming the setting: reach ≤ 0, factors not 0 < low < 1 < high,
/// population < 4, generations < 0, pixels outside 16–1024.
void checkRefinementSettings(const RefinementSettings& settings);

/// Refines `placed` — per point an offset (dx, dy) within the reach and a pressure factor — against
/// `outline` (the stroke's own outline filled in the em square at settings.pixels,
/// strokeOutlineImage): keeps the best of the placement and DE's best, so the IoU never falls.
/// With `glyphStroke`, the placement traced along that stroke's median (each point moved onto the
/// median at its own fraction of the length, within the reach) is a second member DE starts from.
/// Deterministic in (settings.seed, strokeSeed).
StrokeRefinement refinePlacedStroke(PlacedTrajectory& placed, const GrayImage& outline,
                                    const WritingSetup& setup, const RefinementSettings& settings,
                                    std::uint64_t strokeSeed,
                                    const StrokeRecord* glyphStroke = nullptr);

/// Refines every stroke of a composed character of `record` (in stroke order, each seeded by
/// the character and its number), each against its glyph stroke's outline and starting from
/// its median too. A refined stroke the quiz check no longer accepts as its stroke is replaced
/// by the placement traced along the median where that is accepted and fills more of the
/// outline, else by the placement. Returns one entry per stroke.
std::vector<StrokeRefinement> refineCharacter(const CharacterRecord& record,
                                              ComposedCharacter& composed,
                                              const WritingSetup& setup,
                                              const RefinementSettings& settings);

}  // namespace calligraphy
