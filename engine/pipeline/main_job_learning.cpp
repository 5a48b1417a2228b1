// SPDX-License-Identifier: Apache-2.0
// Step 4 of the main job: Algorithm 1 for each class, with checkpoints, resumable.

#include <chrono>

#include "core/errors.h"
#include "core/run_folder_layout.h"
#include "evaluation/model_file.h"
#include "learning/learned_styles.h"
#include "learning/learning_run_folder.h"
#include "learning/stroke_learner.h"
#include "learning/stroke_priors.h"
#include "learning/stroke_type_check.h"
#include "pipeline/learning_timings.h"
#include "pipeline/main_job_steps.h"
#include "robot/stroke_writer.h"

namespace calligraphy {

namespace fs = std::filesystem;

namespace {

void takeLearnState(const LearnState& state, ClassRunResult& result) {
    result.history = state.history;
    result.stages = state.stages;
    result.bestFitness = state.population.bestEverFitness;
    result.bestGeneration = state.population.bestEverGeneration;
    result.meanPath.points = bestModel(state).mean;
    result.meanPath.order = state.settings.order;
}

// The generations still to run, for the step's ETA.
double generationsLeft(const MainJobContext& job, const fs::path& runFolder) {
    double left = 0;
    for (const ClassRunResult& result : job.results.classes) {
        const fs::path folder = learningClassFolder(runFolder, result.stroke);
        int done = 0;
        try {
            if (job.options.resume && isFinishedLearningFolder(folder)) {
                done = job.config.learning.generations;
            } else if (job.options.resume) {
                if (const auto state = readLearningCheckpoint(folder)) {
                    done = state->population.generation;
                }
            }
        } catch (const InputError&) {
            done = 0;  // the class's own step says what is wrong with its checkpoint
        }
        left += job.config.learning.generations - done;
    }
    return left;
}

// What a finished class of a resumed run left, read back.
void keepFinished(MainJobContext& job, ClassRunResult& result, const fs::path& folder,
                  const LearningTimings& timings) {
    const auto state = readLearningCheckpoint(folder);
    if (!state || !state->finished()) {
        throw InputError(folder.string() +
                         ": has quality.json but no finished checkpoint; start the run "
                         "again without --resume");
    }
    takeLearnState(*state, result);
    result.quality = readLearningQuality(folder);
    result.gallery = readLearningGallery(folder);
    result.learnedStyles = readLearnedStyles(folder);
    result.learningSeconds = timings.get(strokeClassId(result.stroke));
    job.progress.note("learning " + strokeClassId(result.stroke) + ": already finished, kept");
}

// Shared by the classes of one session.
struct LearningSession {
    std::unique_ptr<StrokeWriter> writer;
    std::unique_ptr<StrokeTypeCheck> typeCheck;  // built when the first class finishes
    LearningTimings timings;
    double generationsDone = 0;
    int generationsThisSession = 0;
};

enum class Learnt { Finished, Stopped };

Learnt learnOne(MainJobContext& job, LearningSession& session, ClassRunResult& result,
                std::size_t index, const fs::path& folder) {
    const RunConfig& config = job.config;
    const std::string id = strokeClassId(result.stroke);
    const std::size_t classCount = job.results.classes.size();
    StrokeEvaluator evaluator = loadEvaluator(job.cache->modelPath(result.stroke));
    StrokeLearner learner(learnSettingsFor(config, result.stroke), *session.writer, evaluator);
    const StrokePriors priors =
        measureStrokePriors(*job.dataset, result.stroke, defaultWritingSetup().mapping.gamma);
    learner.setGuide({&*job.classifier, &priors});
    std::optional<LearnState> saved;
    if (job.options.resume && (saved = readLearningCheckpoint(folder))) {
        learner.resume(std::move(*saved));
        job.progress.note("learning " + id + ": resuming after generation " +
                          std::to_string(learner.state().population.generation));
    } else {
        learner.start();
    }
    const auto begin = std::chrono::steady_clock::now();
    LearningLoop loop;
    loop.checkpointEvery = config.learning.checkpointEvery;
    loop.stop = job.options.stop;
    loop.onGeneration = [&](const DeLogLine& line) {
        session.generationsDone += 1;
        ++session.generationsThisSession;
        job.progress.update(session.generationsDone,
                            id + " (" + std::to_string(index + 1) + "/" +
                                std::to_string(classCount) + ") generation " +
                                std::to_string(line.generation) + "/" +
                                std::to_string(config.learning.generations) + ": best " +
                                fixedDigits(line.best, 4) + ", mean " + fixedDigits(line.mean, 4));
        if (job.options.onGeneration) {
            job.options.onGeneration(session.generationsThisSession);
        }
        if (job.options.onLearningGeneration) {
            job.options.onLearningGeneration(result.stroke, line);
        }
    };
    const bool finished = runLearningGenerations(folder, learner, loop);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    if (!finished) {
        session.timings.add(id, seconds);
        job.progress.note("learning " + id + ": stopped after generation " +
                          std::to_string(learner.state().population.generation) +
                          " with a checkpoint; continue with --resume");
        return Learnt::Stopped;
    }
    if (!session.typeCheck) {
        session.typeCheck = std::make_unique<StrokeTypeCheck>(*job.dataset);
    }
    result.quality =
        writeLearningResults(folder, learner, {&*job.classifier, session.typeCheck.get(), &priors},
                             config.gallery.count, nullptr);
    // The gallery and styles as the folder keeps them (8-bit PNGs), as a resumed run reads a
    // finished class back: the figures of the two are then the same, byte for byte.
    result.gallery = readLearningGallery(folder);
    result.learnedStyles = readLearnedStyles(folder);
    session.timings.add(id, seconds);
    takeLearnState(learner.state(), result);
    result.learningSeconds = session.timings.get(id);
    job.progress.note(
        "learning " + id + ": final mean " + fixedDigits(result.history.back().mean, 4) +
        ", best " + fixedDigits(result.bestFitness, 4) + ", recognised " +
        fixedDigits(result.quality.recognisedAsClass * 100, 0) + " % → " + folder.string());
    return Learnt::Finished;
}

}  // namespace

bool learnClassesStep(MainJobContext& job) {
    const RunConfig& config = job.config;
    const RunFolderLayout layout(job.options.out);
    const fs::path runFolder = layout.learnFolders();
    LearningSession session{makeStrokeWriter(config.learning.writer), nullptr,
                            LearningTimings(layout.timings())};
    if (job.options.resume) {
        session.timings.load();
    }
    const std::size_t classCount = job.results.classes.size();
    job.progress.beginStep(4, kMainJobSteps, "learning",
                           std::to_string(classCount) +
                               " classes, Np = " + std::to_string(config.learning.population) +
                               (config.learning.islands > 1
                                    ? " on " + std::to_string(config.learning.islands) + " islands"
                                    : std::string()) +
                               ", G = " + std::to_string(config.learning.generations) +
                               ", l = " + std::to_string(config.learning.samples),
                           generationsLeft(job, runFolder));
    for (std::size_t i = 0; i < classCount; ++i) {
        ClassRunResult& result = job.results.classes[i];
        if (!result.failure.empty()) {
            continue;
        }
        const fs::path folder = learningClassFolder(runFolder, result.stroke);
        try {
            if (job.options.resume && isFinishedLearningFolder(folder)) {
                keepFinished(job, result, folder, session.timings);
                continue;
            }
            if (job.stopRequested()) {
                return false;
            }
            if (learnOne(job, session, result, i, folder) == Learnt::Stopped) {
                return false;
            }
        } catch (const std::exception& error) {
            job.fail(result, "learning", error.what());
        }
    }
    return true;
}

}  // namespace calligraphy
