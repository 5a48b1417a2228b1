// SPDX-License-Identifier: Apache-2.0
#include "characters/character_evaluation.h"

#include <algorithm>

#include "characters/em_square.h"
#include "characters/round_pen.h"
#include "characters/stroke_blob_check.h"

namespace calligraphy {

bool CharacterMeasure::quizAccepted() const {
    return std::all_of(strokes.begin(), strokes.end(),
                       [](const StrokeMeasure& stroke) { return stroke.quizAccepted; });
}

EvaluatedCharacter evaluateCharacter(const StrokeDataset& dataset, std::uint32_t character,
                                     const CharacterModels& models, const WritingSetup& setup,
                                     const CompositionSettings& settings, int pixels,
                                     const RefinementSettings& refinement, WriterKind writer,
                                     const RefinedCharacter* refinedElsewhere) {
    const CharacterRecord& record = dataset.characters().at(character);
    EvaluatedCharacter result;
    result.composed = composeCharacter(dataset, character, models, setup, settings);
    if (refinement.enabled) {
        result.refinement = refinedElsewhere != nullptr
                                ? applyRefinement(*refinedElsewhere, result.composed)
                                : refineCharacter(record, result.composed, setup, refinement);
    }
    result.written = writeCharacter(setup, result.composed, pixels, writer);
    result.glyph = glyphImage(record, pixels);
    CharacterMeasure& measure = result.measure;
    measure.character = character;
    measure.codepoint = record.codepoint;
    measure.written = compareInk(result.written.ink, result.glyph);
    measure.roundPen = compareInk(roundPenImage(record, pixels), result.glyph);
    for (std::size_t s = 0; s < record.strokes.size(); ++s) {
        const ComposedStroke& composed = result.composed.strokes[s];
        StrokeMeasure stroke;
        stroke.type = composed.type;
        stroke.writtenBy = composed.writtenBy;
        stroke.fitResidual = composed.placed.fitResidual;
        stroke.ink =
            compareInk(result.written.strokeInk[s], strokeOutlineImage(record.strokes[s], pixels));
        stroke.quizProblem = placedQuizProblem(composed.placed.trajectory, record, s);
        stroke.quizAccepted = stroke.quizProblem == "none";
        stroke.blob = placedStrokeIsBlob(composed.placed.trajectory, record.strokes[s], setup);
        measure.strokes.push_back(stroke);
    }
    return result;
}

}  // namespace calligraphy
