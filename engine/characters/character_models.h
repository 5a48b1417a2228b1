// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <array>
#include <filesystem>
#include <optional>

#include "learning/learned_model.h"

namespace calligraphy {

/// The learned models a composition draws on: each class's or type's RUN/<id>/model.json of one
/// run folder (what `learn` and `run` leave; a main job's models are in DIR/run). Types the run
/// has not learnt are absent; a character needing one is refused when it is composed.
struct CharacterModels {
    std::filesystem::path run;
    std::array<std::optional<LearnedModel>, kStrokeTypeCount> byType;

    /// Whose model writes a stroke of this type: the type itself where the run learnt it,
    /// otherwise its writtenBy class (strokes/stroke_class.h).
    StrokeClass writerOf(StrokeClass type) const;
    /// InputError naming the class, the run folder and what to do when the run has no model.
    const LearnedModel& model(StrokeClass stroke) const;
};

/// Reads every class's and type's model.json the folder has; InputError when the folder does not
/// exist, holds no model at all (naming the folder and that `learn` or `run` makes them), or one of
/// its model files is malformed.
CharacterModels readCharacterModels(const std::filesystem::path& run);

}  // namespace calligraphy
