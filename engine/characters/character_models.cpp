// SPDX-License-Identifier: Apache-2.0
#include "characters/character_models.h"

#include "core/errors.h"

namespace calligraphy {

StrokeClass CharacterModels::writerOf(StrokeClass type) const {
    return byType[static_cast<std::size_t>(type)] ? type : strokeClassInfo(type).writtenBy;
}

const LearnedModel& CharacterModels::model(StrokeClass stroke) const {
    const auto& found = byType[static_cast<std::size_t>(stroke)];
    if (!found) {
        const StrokeClassInfo& info = strokeClassInfo(stroke);
        throw InputError(run.string() + ": no learned model for class " + std::string(info.id) +
                         " (" + std::string(info.hanzi) +
                         "), which the text needs: run `learn --class " + std::string(info.id) +
                         "` into it, or `run` for all nine");
    }
    return *found;
}

CharacterModels readCharacterModels(const std::filesystem::path& run) {
    if (!std::filesystem::is_directory(run)) {
        throw InputError(run.string() + ": no such run folder");
    }
    CharacterModels models;
    models.run = run;
    bool any = false;
    for (const StrokeClassInfo& info : strokeTypeTable()) {
        if (std::filesystem::exists(learnedModelPath(run, info.stroke))) {
            models.byType[static_cast<std::size_t>(info.stroke)] =
                readLearnedModel(run, info.stroke);
            any = true;
        }
    }
    if (!any) {
        throw InputError(run.string() +
                         ": no learned model (<class>/model.json) in this folder: give the folder "
                         "`learn --out` wrote, or DIR/run of a `run --out DIR`");
    }
    return models;
}

}  // namespace calligraphy
