// SPDX-License-Identifier: Apache-2.0
// The session's whole characters: the Characters panel's text composed from the
// learnt models, written by the arm and measured against the glyphs, on a worker.

#include <memory>

#include "characters/character_text.h"
#include "characters/character_writer.h"
#include "core/parallel.h"
#include "learning/learned_model.h"
#include "session/studio_session.h"
#include "session/worker_threads.h"

namespace calligraphy::ui {

CharacterModels StudioSession::sessionCharacterModels() const {
    CharacterModels models;
    models.run = "this session's runs";
    for (const LearningRun& run : runs_) {  // later runs of a class replace earlier ones
        if (run.state.population.bestEver.empty()) {
            continue;
        }
        // Through model.json's own text, so a session's model composes exactly as the file
        // `learn` writes for it would.
        const StrokeClass stroke = run.state.settings.stroke;
        models.byType[static_cast<std::size_t>(stroke)] = parseLearnedModelJson(
            trajectoryModelJson(run.state), "the session's " + strokeClassId(stroke) + " run");
    }
    return models;
}

void StudioSession::writeCharacters(const CharacterRequest& request) {
    const QString what = tr("Writing characters");
    CharacterModels models;
    try {
        models = request.modelsFolder.isEmpty()
                     ? sessionCharacterModels()
                     : readCharacterModels(request.modelsFolder.toStdString());
    } catch (const std::exception& error) {
        fail(what, QString::fromStdString(error.what()));
        return;
    }
    const StrokeDataset* dataset = &dataset_;
    workers_->start([this, what, request, models, dataset] {
        try {
            auto text = std::make_shared<WrittenText>();
            text->request = request;
            text->setup = characterWritingSetup();
            CompositionSettings composition;
            composition.style = request.style;
            composition.seed = request.seed;
            RefinementSettings refinement;
            refinement.enabled = request.refine;
            refinement.seed = request.seed;
            const std::vector<std::uint32_t> characters =
                parseCharacterText(*dataset, request.text.toStdString());
            text->characters.resize(characters.size());
            parallelFor(characters.size(), [&](std::size_t i) {
                text->characters[i] = evaluateCharacter(*dataset, characters[i], models,
                                                        text->setup, composition, 256, refinement);
            });
            post(this, [this, text] { emit charactersWritten(*text); });
        } catch (const std::exception& error) {
            post(this, [this, what, reason = QString::fromStdString(error.what())] {
                fail(what, reason);
            });
        }
    });
}

}  // namespace calligraphy::ui
