// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "characters/character_writer.h"
#include "characters/ink_metrics.h"
#include "characters/refined_character.h"
#include "characters/stroke_refinement.h"

namespace calligraphy {

/// One stroke of a written character against its own outline.
struct StrokeMeasure {
    std::size_t type = 0;  ///< into strokeTypeTable()
    StrokeClass writtenBy{};
    double fitResidual = 0;  ///< the placement's Procrustes residual
    InkComparison ink;
    /// The stroke-order quiz check of its path as the arm writes it against the stroke's
    /// median (grading/quiz_check.h): still the stroke, in its place, its direction, its shape.
    bool quizAccepted = false;
    std::string quizProblem;  ///< quizProblemId of the first rule it fails ("none" if accepted)
    /// A blob by the galleries' check against the glyph's stroke (stroke_blob_check.h).
    bool blob = false;
};

/// A written character against its glyph, with the round-pen yardstick (round_pen.h) beside it.
struct CharacterMeasure {
    std::uint32_t character = 0;
    char32_t codepoint = 0;
    InkComparison written;   ///< the arm's ink against the glyph
    InkComparison roundPen;  ///< the round pen along the medians against the glyph
    std::vector<StrokeMeasure> strokes;
    /// Every stroke passes the quiz check, in order: the character is written as strokes.
    bool quizAccepted() const;
};

/// Everything one character's writing leaves: the images and the figures.
struct EvaluatedCharacter {
    ComposedCharacter composed;
    std::vector<StrokeRefinement> refinement;  ///< per stroke, when refined
    WrittenCharacter written;
    GrayImage glyph;  ///< the font's outlines filled, same em square
    CharacterMeasure measure;
};

/// Composes, refines when refinement.enabled (stroke_refinement.h, against the kinematic
/// writer's ink; with `refinedElsewhere`, the refinement that refineComposedCharacter made of
/// it with the same settings, in place of the search), writes with `writer` and measures one
/// character at `pixels` per em square.
EvaluatedCharacter evaluateCharacter(const StrokeDataset& dataset, std::uint32_t character,
                                     const CharacterModels& models, const WritingSetup& setup,
                                     const CompositionSettings& settings, int pixels = 256,
                                     const RefinementSettings& refinement = {},
                                     WriterKind writer = WriterKind::Kinematic,
                                     const RefinedCharacter* refinedElsewhere = nullptr);

}  // namespace calligraphy
