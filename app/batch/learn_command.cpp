// SPDX-License-Identifier: Apache-2.0
// `--batch learn`: Algorithm 1 for one or more stroke classes, with checkpoints and --resume.
//
// It writes RUN/<class>/ (history.csv, gallery/, stages/, model.json, checkpoint, gallery.png,
// stages.png, quality.json) through engine/learning/learning_run_folder.h, which the main job
// `run` shares.

#include <sys/resource.h>

#include <chrono>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <optional>

#include "batch/batch_command.h"
#include "batch/batch_main.h"
#include "batch/command_line.h"
#include "batch/common_options.h"
#include "core/errors.h"
#include "core/folder_lock.h"
#include "core/settings_table.h"
#include "evaluation/model_file.h"
#include "evaluation/stroke_type_classifier.h"
#include "learning/learn_memory.h"
#include "learning/learned_styles.h"
#include "learning/learning_run_folder.h"
#include "learning/stroke_learner.h"
#include "learning/stroke_priors.h"
#include "learning/stroke_type_check.h"
#include "pipeline/run_folder_guard.h"
#include "strokes/dataset_file.h"

namespace calligraphy::batch {

namespace fs = std::filesystem;

namespace {

double peakMemoryMiB() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return static_cast<double>(usage.ru_maxrss) / 1024.0;  // Linux: kilobytes
}

// The independent check (built once: it renders the nine classes' test strokes).
const StrokeTypeCheck& typeCheck() {
    static const StrokeTypeCheck check(defaultDataset());
    return check;
}

// " (the rest: 横折钩 hengzhegou 20, unrecognised 2)", or nothing when every sample was read
// as the class.
std::string misreadingsInBrackets(const LearningQuality& quality, StrokeClass stroke) {
    const std::string misreadings = describeMisreadings(quality, stroke);
    return misreadings.empty() ? "" : " (the rest: " + misreadings + ")";
}

void writeResults(const fs::path& folder, StrokeLearner& learner, const QualityJudge& judge) {
    const LearnState& state = learner.state();
    const StrokeClass stroke = state.settings.stroke;
    const LearningQuality quality = writeLearningResults(folder, learner, judge);
    std::cout << std::fixed << std::setprecision(4) << strokeClassInfo(stroke).id
              << ": best fitness " << state.population.bestEverFitness << " (generation "
              << state.population.bestEverGeneration << "), final mean "
              << (state.history.empty() ? 0.0 : state.history.back().mean)
              << ", gallery mean score " << quality.galleryMeanScore << ", recognised as "
              << strokeClassInfo(stroke).id << " " << std::setprecision(0)
              << quality.recognisedAsClass * 100 << " %" << misreadingsInBrackets(quality, stroke)
              << ", diversity " << std::setprecision(4) << quality.galleryPairwiseDifference
              << " (real strokes " << quality.realPairwiseDifference << "), mean path direction "
              << std::setprecision(2) << quality.meanPathDirection << " and path/centre line "
              << quality.meanPathRetrace << ", true size in range " << std::setprecision(0)
              << quality.extentInRange * 100 << " % → " << folder.string() << "\n";
    // The style images of an earlier run were replaced; what a user put beside them stays.
    for (const fs::path& kept : foreignStyleFiles(folder)) {
        std::cout << "kept " << kept.string() << " (not written by the studio)\n";
    }
}

int learn(const std::vector<std::string>& arguments) {
    const std::vector<OptionSpec> specs{
        kEvaluatorsOption,
        {"--class", "ID", "the stroke class or type to learn", true},
        {"--out", "RUN", "run folder: RUN/<class>/…"},
        settingOption(settings::kGenerations),
        settingOption(settings::kPopulation),
        settingOption(settings::kSamples),
        settingOption(settings::kPoints),
        settingOption(settings::kF),
        settingOption(settings::kCr),
        settingOption(settings::kSeed),
        settingOption(settings::kWriter),
        settingOption(settings::kOrder),
        settingOption(settings::kFitness),
        settingOption(settings::kIslands),
        settingOption(settings::kMigrationInterval),
        settingOption(settings::kCheckpointEvery),
        {"--resume", "", "continue from RUN/<class>/checkpoint where there is one"},
        {"--stop-after", "G",
         "stop after generation G with a checkpoint, to continue later with --resume"},
    };
    const std::optional<ParsedOptions> parsed = parseCommandLine(
        arguments, specs,
        {"learn", synopsisOf("learn", specs, {"--models", "--class", "--out"}),
         "Learns the trajectory model of a stroke by differential evolution (the paper's "
         "Algorithm 1) against the class's evaluator, and writes RUN/<class>/history.csv, "
         "gallery/NNN.png (25 samples), stages/NN.png (15), model.json and checkpoint. A resumed "
         "run ends bit-identical to an uninterrupted one. Prints the time per generation split "
         "into writing, scoring and DE."});
    if (!parsed) {
        return kExitSuccess;
    }
    const ParsedOptions& options = *parsed;
    const fs::path models = options.required("--models");
    const fs::path run = options.required("--out");
    if (options.all("--class").empty()) {
        throw InputError("learn needs --class ID (the stroke to learn)");
    }
    LearnSettings base;
    base.generations = static_cast<int>(options.integer(settings::kGenerations));
    base.populationSize = static_cast<int>(options.integer(settings::kPopulation));
    base.samples = static_cast<int>(options.integer(settings::kSamples));
    base.points = static_cast<int>(options.integer(settings::kPoints));
    base.F = options.number(settings::kF);
    base.Cr = options.number(settings::kCr);
    base.seed = static_cast<std::uint64_t>(options.integer(settings::kSeed));
    base.writer = writerKindFromName(options.choice(settings::kWriter));
    base.order = pointOrderFromName(options.choice(settings::kOrder));
    base.fitness = fitnessKindFromName(options.choice(settings::kFitness));
    base.islands = static_cast<int>(options.integer(settings::kIslands));
    base.migrationInterval = static_cast<int>(options.integer(settings::kMigrationInterval));
    const int every = static_cast<int>(options.integer(settings::kCheckpointEvery));
    const int stopAfter =
        static_cast<int>(options.integer("--stop-after", base.generations, 1, base.generations));
    checkLearnSettings(base);
    checkLearnMemory(base);
    // Before anything is written: a file or a folder of the user's is refused (a folder is a
    // run folder only by the mark this program writes); then one writer per run folder, and
    // what killed runs left half-written goes.
    const std::vector<StrokeClass> classes = chooseClasses(options);
    checkLearnFolder(run);
    const FolderLock lock(run, "run folder");
    markRunFolder(run, kLearnFolderKind);
    removeStaleTemporaries(run);

    const auto writer = makeStrokeWriter(base.writer);
    // Both fitnesses need the classifier: the class fitness learns with it, and every gallery is
    // judged by it.
    const fs::path classifierFile = strokeTypeClassifierPath(models);
    std::optional<StrokeTypeClassifier> classifier;
    for (const StrokeClass stroke : classes) {
        const std::string id(strokeClassInfo(stroke).id);
        LearnSettings settings = base;
        settings.stroke = stroke;
        StrokeEvaluator evaluator = loadEvaluatorFor(evaluatorPath(models, stroke), stroke);
        if (!classifier) {
            if (!fs::exists(classifierFile)) {
                throw InputError(classifierFile.string() +
                                 ": not found; train it with `--batch train-classifier --out " +
                                 models.string() + "`");
            }
            classifier = loadStrokeTypeClassifier(classifierFile);
        }
        StrokeLearner learner(settings, *writer, evaluator);
        const StrokePriors priors =
            measureStrokePriors(defaultDataset(), stroke, writer->setup().mapping.gamma);
        learner.setGuide({&*classifier, &priors});
        const fs::path folder = learningClassFolder(run, stroke);
        const auto begin = std::chrono::steady_clock::now();
        std::optional<LearnState> saved;
        if (options.has("--resume") && (saved = readLearningCheckpoint(folder))) {
            learner.resume(std::move(*saved));
            std::cerr << "learn: " << id << ": resuming after generation "
                      << learner.state().population.generation << "\n";
        } else {
            learner.start();
        }
        const int firstGeneration = learner.state().population.generation;
        LearningLoop loop;
        loop.checkpointEvery = every;
        loop.stopAfter = stopAfter;
        loop.onGeneration = [&](const DeLogLine& line) {
            if (line.generation % 25 == 0 || learner.state().finished()) {
                std::cerr << "learn: " << id << " generation " << line.generation << "/"
                          << settings.generations << ": mean " << std::fixed << std::setprecision(4)
                          << line.mean << ", max " << line.max << ", best " << line.best
                          << ", spread " << line.spread << "\n";
            }
        };
        runLearningGenerations(folder, learner, loop);
        const int ran = learner.state().population.generation - firstGeneration;
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
        if (!learner.state().finished()) {
            std::cout << id << ": stopped after generation "
                      << learner.state().population.generation << "; continue with --resume\n";
            continue;
        }
        // The split is taken before the gallery is written, so it covers the generations only.
        const double writing = learner.writingSeconds(), scoring = learner.scoringSeconds(),
                     de = learner.deSeconds();
        writeResults(folder, learner, {&*classifier, &typeCheck(), &priors});
        if (ran > 0) {
            const double perGeneration = 1000.0 / ran;
            std::cout << std::fixed << std::setprecision(1) << id << ": timing: " << ran
                      << " generations in " << seconds << " s; per generation "
                      << seconds * perGeneration << " ms = writing " << writing * perGeneration
                      << " ms + scoring " << scoring * perGeneration << " ms + DE and the rest "
                      << de * perGeneration << " ms; peak memory " << peakMemoryMiB() << " MiB\n";
        }
    }
    return kExitSuccess;
}

}  // namespace

std::vector<BatchCommand> learningCommands() {
    return {{"learn", "learns a stroke's trajectory model by differential evolution (Algorithm 1)",
             learn}};
}

}  // namespace calligraphy::batch
