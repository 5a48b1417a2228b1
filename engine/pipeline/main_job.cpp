#include "pipeline/main_job.h"

#include <algorithm>
#include <chrono>
#include <iomanip>
#include <map>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/json_reading.h"
#include "core/statistics.h"
#include "evaluation/evaluator_training.h"
#include "evaluation/model_file.h"
#include "evaluation/stroke_type_classifier.h"
#include "evaluation/verification.h"
#include "io/color_image_file.h"
#include "learning/learning_run_folder.h"
#include "learning/stroke_learner.h"
#include "learning/stroke_priors.h"
#include "learning/stroke_type_check.h"
#include "learning/stroke_type_training.h"
#include "pipeline/evaluator_cache.h"
#include "pipeline/progress_reporter.h"
#include "pipeline/run_report.h"
#include "pipeline/run_results.h"
#include "render/gl_proc_loader.h"
#include "render/writing_render.h"
#include "robot/stroke_writer.h"
#include "strokes/dataset_file.h"
#include "strokes/training_sets.h"

namespace calligraphy {

namespace fs = std::filesystem;

namespace {

constexpr int kSteps = 7;

// Discards what a progress stream would say when the caller wants silence.
class NullBuffer : public std::streambuf {
  protected:
    int overflow(int c) override { return c; }
};

std::string fixed(double value, int digits) {
    std::ostringstream text;
    text << std::fixed << std::setprecision(digits) << value;
    return text.str();
}

std::string classId(StrokeClass stroke) {
    return std::string(strokeClassInfo(stroke).id);
}

bool stopRequested(const MainJobOptions& options) {
    return options.stop != nullptr && options.stop->load();
}

TrainingOptions trainingOptions(const RunConfig& config) {
    TrainingOptions training;
    training.maxEpochs = config.evaluator.epochs;
    training.batchSize = config.evaluator.batch;
    training.patience = config.evaluator.patience;
    training.learningRate = static_cast<float>(config.evaluator.learningRate);
    training.validationFraction = config.evaluator.validationFraction;
    training.seed = config.seed;
    return training;
}

LearnSettings learnSettings(const RunConfig& config, StrokeClass stroke) {
    LearnSettings settings;
    settings.stroke = stroke;
    settings.generations = config.learning.generations;
    settings.populationSize = config.learning.population;
    settings.samples = config.learning.samples;
    settings.points = config.learning.points;
    settings.F = config.learning.F;
    settings.Cr = config.learning.Cr;
    settings.seed = config.seed;
    settings.order = config.learning.order;
    settings.writer = config.learning.writer;
    settings.fitness = config.learning.fitness;
    return settings;
}

// Learning seconds per class, kept in DIR/timings.json across the sessions of a resumed run.
class Timings {
  public:
    explicit Timings(fs::path file) : file_(std::move(file)) {}

    void load() {
        if (!fs::exists(file_)) {
            return;
        }
        const auto json = readOutsideJson(file_, file_.string());
        try {
            for (auto it = json.begin(); it != json.end(); ++it) {
                seconds_[it.key()] = it->at("learning_seconds").get<double>();
            }
        } catch (const nlohmann::json::exception& error) {
            throw InputError(file_.string() + ": unreadable (" + error.what() + ")");
        }
    }
    double get(const std::string& id) const {
        const auto it = seconds_.find(id);
        return it == seconds_.end() ? 0.0 : it->second;
    }
    void add(const std::string& id, double seconds) {
        seconds_[id] += seconds;
        nlohmann::ordered_json json = nlohmann::ordered_json::object();
        for (const auto& [key, value] : seconds_) {
            json[key] = {{"learning_seconds", value}};
        }
        writeFileAtomically(file_, json.dump(2) + "\n");
    }

  private:
    fs::path file_;
    std::map<std::string, double> seconds_;
};

void prepareFolder(const RunConfig& config, const MainJobOptions& options) {
    const fs::path& out = options.out;
    const fs::path stored = out / "config.json";
    if (options.resume) {
        if (!fs::exists(stored)) {
            throw InputError("--resume: " + out.string() +
                             " holds no run to resume (no config.json); start it without --resume");
        }
        const RunConfig previous = loadRunConfig(stored);
        const std::string difference = firstConfigDifference(config, previous);
        if (!difference.empty()) {
            throw InputError("--resume: the configuration differs from the run in " + out.string() +
                             " at \"" + difference + "\" (" + stored.string() +
                             "); resume with that configuration or start a new run");
        }
        return;
    }
    // A fresh run replaces the outputs of an earlier one, never the evaluator cache, and only
    // the names this job writes.
    for (const char* name : {"run", "figures", "verification", "renders"}) {
        fs::remove_all(out / name);
    }
    for (const char* name : {"report.html", "summary.json", "timings.json"}) {
        fs::remove(out / name);
    }
    writeFileAtomically(stored, runConfigJson(config));
}

// "hanzi-writer-data 2.0.1, cnchar 3.2.6, …": the packages the data came from.
std::string provenanceLine(const StrokeDataset& dataset) {
    std::string line;
    for (const auto& [key, value] : dataset.provenance()) {
        if (key.rfind("npm:", 0) == 0) {
            line += (line.empty() ? "" : ", ") + key.substr(4) + " " + value;
        }
    }
    return line.empty() ? "provenance unknown" : line;
}

// Step 3 on the first strokes_per_grade strokes of each grade (makeGradedStrokes cycles through
// its kinds of distortion, so a prefix keeps the mix).
void verify(StrokeEvaluator& evaluator, const StrokeDataset& dataset, const RunConfig& config,
            ClassRunResult& result, const fs::path& csvPath) {
    const ClassVerification full = verifyEvaluator(evaluator, dataset, config.verification.seed);
    std::ostringstream csv;
    csv << "grade,kind,score\n" << std::fixed << std::setprecision(6);
    std::vector<double> scores, grades;
    for (std::size_t i = 0; i < full.strokes.size(); ++i) {
        const auto grade = static_cast<std::size_t>(full.strokes[i].grade);
        if (result.scoresByGrade[grade].size() >=
            static_cast<std::size_t>(config.verification.strokesPerGrade)) {
            continue;
        }
        result.scoresByGrade[grade].push_back(full.scores[i]);
        scores.push_back(full.scores[i]);
        grades.push_back(static_cast<double>(grade));
        csv << gradeName(full.strokes[i].grade) << "," << full.strokes[i].kind << ","
            << full.scores[i] << "\n";
    }
    for (std::size_t g = 0; g < 3; ++g) {
        result.medians[g] = median(result.scoresByGrade[g]);
    }
    result.aucGoodVsPoor = rocAuc(result.scoresByGrade[2], result.scoresByGrade[0]);
    result.spearman = spearmanRho(scores, grades);
    result.meetsTarget = result.medians[0] < result.medians[1] &&
                         result.medians[1] < result.medians[2] && result.aucGoodVsPoor >= 0.95;
    writeFileAtomically(csvPath, csv.str());
}

void takeLearnState(const LearnState& state, ClassRunResult& result) {
    result.history = state.history;
    result.stages = state.stages;
    result.bestFitness = state.population.bestEverFitness;
    result.bestGeneration = state.population.bestEverGeneration;
    result.meanPath.points = bestModel(state).mean;
    result.meanPath.order = state.settings.order;
}

}  // namespace

MainJobOutcome runMainJob(const RunConfig& config, const MainJobOptions& options) {
    NullBuffer nullBuffer;
    std::ostream silent(&nullBuffer);
    ProgressReporter progress(options.progress != nullptr ? *options.progress : silent);
    const fs::path& out = options.out;
    prepareFolder(config, options);

    RunResults results;
    results.config = config;
    const std::size_t classCount = config.classes.size();
    for (const StrokeClass stroke : config.classes) {
        results.classes.emplace_back();
        results.classes.back().stroke = stroke;
    }

    // 1. The dataset.
    progress.beginStep(1, kSteps, "dataset", config.dataset, 0);
    StrokeDataset storage;
    if (config.dataset != "embedded") {
        storage = loadDatasetFile(config.dataset);
    }
    const StrokeDataset& dataset = config.dataset == "embedded" ? defaultDataset() : storage;
    results.dataset = identifyDataset(config.dataset);
    results.datasetProvenance = provenanceLine(dataset);
    progress.note("dataset: " + std::to_string(dataset.characters().size()) + " characters, " +
                  std::to_string(dataset.strokeCount()) + " strokes (" + results.datasetProvenance +
                  ")");

    // 2. The evaluators, from the cache or trained into it.
    const TrainingOptions training = trainingOptions(config);
    results.cacheKey = evaluatorCacheKey(results.dataset, training);
    const fs::path cacheRoot = !options.cache.empty()            ? options.cache
                               : !config.evaluator.cache.empty() ? fs::path(config.evaluator.cache)
                                                                 : out / "evaluators";
    const EvaluatorCache cache(cacheRoot, results.cacheKey);
    results.cacheFolder = cache.folder();
    std::vector<StrokeClass> toTrain;
    // The cached models, loaded once here (to know they still load) and handed to step 3.
    std::vector<std::optional<StrokeEvaluator>> cached(classCount);
    for (std::size_t i = 0; i < classCount; ++i) {
        cached[i] = cache.find(config.classes[i]);
        if (!cached[i]) {
            toTrain.push_back(config.classes[i]);
        }
    }
    progress.beginStep(2, kSteps, "evaluators",
                       std::to_string(classCount - toTrain.size()) + " of " +
                           std::to_string(classCount) + " cached in " + cache.folder().string(),
                       static_cast<double>(toTrain.size()) * training.maxEpochs);
    double epochsDone = 0;
    for (std::size_t i = 0; i < toTrain.size(); ++i) {
        if (stopRequested(options)) {
            return MainJobOutcome::Interrupted;
        }
        const StrokeClass stroke = toTrain[i];
        const std::string id = classId(stroke);
        const std::vector<GrayImage> images =
            renderSamples(dataset, selectClassSamples(dataset, stroke).train);
        StrokeEvaluator evaluator(stroke);
        TrainingCallbacks callbacks;
        callbacks.stop = options.stop;
        callbacks.onEpoch = [&](const EpochRecord& epoch) {
            epochsDone += 1;
            progress.update(epochsDone, id + " (" + std::to_string(i + 1) + "/" +
                                            std::to_string(toTrain.size()) + ") epoch " +
                                            std::to_string(epoch.epoch) + "/" +
                                            std::to_string(training.maxEpochs) +
                                            ": validation loss " + fixed(epoch.validationLoss, 3));
            return true;
        };
        trainEvaluator(evaluator, images, training, callbacks);
        if (evaluator.training().cancelled || stopRequested(options)) {
            return MainJobOutcome::Interrupted;  // a half-trained evaluator is not cached
        }
        progress.skip(training.maxEpochs - evaluator.training().epochsRun);
        evaluator.training().datasetSource =
            config.dataset + " (" + results.datasetProvenance + ")";
        cache.store(evaluator);
        progress.note("evaluator " + id + ": " + std::to_string(evaluator.training().epochsRun) +
                      " epochs → " + cache.modelPath(stroke).string());
    }

    // The stroke-type classifier: the class fitness learns with it and every gallery is judged by
    // it. Cached beside the evaluators (the same data and seed make the same classifier).
    StrokeTypeTrainingOptions classifierOptions;
    classifierOptions.seed = config.seed;
    classifierOptions.epochs = config.classifier.epochs;
    classifierOptions.perLabel = static_cast<std::size_t>(config.classifier.perType);
    classifierOptions.fakes = static_cast<std::size_t>(config.classifier.fakes);
    StrokeTypeClassifier classifier = [&] {
        const fs::path path = strokeTypeClassifierPath(cache.folder());
        const fs::path keyPath = cache.folder() / "stroke-types.key";
        const std::string key = "epochs=" + std::to_string(classifierOptions.epochs) +
                                "\nper_type=" + std::to_string(classifierOptions.perLabel) +
                                "\nfakes=" + std::to_string(classifierOptions.fakes) + "\n";
        const auto readKey = [&] {
            const std::vector<std::uint8_t> bytes = readFileBytes(keyPath);
            return std::string(bytes.begin(), bytes.end());
        };
        if (fs::exists(path) && fs::exists(keyPath) && readKey() == key) {
            try {
                return loadStrokeTypeClassifier(path);
            } catch (const InputError& error) {
                progress.note(std::string("stroke-type classifier: ") + error.what() +
                              "; training it again");
            }
        }
        progress.note("stroke-type classifier: training on every stroke type and generated fakes");
        StrokeTypeClassifier trained = trainStrokeTypeClassifier(
            dataset, classifierOptions,
            [&](int epoch, int epochs, double accuracy) {
                progress.note("stroke-type classifier: epoch " + std::to_string(epoch) + "/" +
                              std::to_string(epochs) + ", held-out accuracy " + fixed(accuracy, 3));
            },
            options.stop);
        fs::create_directories(cache.folder());
        saveStrokeTypeClassifier(trained, path);
        writeFileAtomically(keyPath, key);
        return trained;
    }();
    if (stopRequested(options)) {
        return MainJobOutcome::Interrupted;
    }

    // 3. Verification against graded strokes (Fig. 6).
    progress.beginStep(
        3, kSteps, "verification",
        std::to_string(config.verification.strokesPerGrade) + " graded strokes per grade and class",
        static_cast<double>(classCount));
    for (std::size_t i = 0; i < classCount; ++i) {
        ClassRunResult& result = results.classes[i];
        const std::string id = classId(result.stroke);
        StrokeEvaluator evaluator =
            cached[i] ? std::move(*cached[i]) : loadEvaluator(cache.modelPath(result.stroke));
        cached[i].reset();
        const TrainingRecord& record = evaluator.training();
        result.evaluatorFromCache =
            std::find(toTrain.begin(), toTrain.end(), result.stroke) == toTrain.end();
        result.evaluatorEpochs = record.epochsRun;
        result.evaluatorBestEpoch = record.bestEpoch;
        for (const EpochRecord& epoch : record.history) {
            result.evaluatorTrainingSeconds += epoch.seconds;
        }
        verify(evaluator, dataset, config, result, out / "verification" / (id + ".csv"));
        progress.update(static_cast<double>(i + 1),
                        id + ": AUC " + fixed(result.aucGoodVsPoor, 3) + ", medians " +
                            fixed(result.medians[0], 2) + " < " + fixed(result.medians[1], 2) +
                            " < " + fixed(result.medians[2], 2),
                        true);
    }

    // 4–5. Learning each stroke, its gallery and styles.
    const fs::path runFolder = out / "run";
    Timings timings(out / "timings.json");
    if (options.resume) {
        timings.load();
    }
    double generationsLeft = 0;
    for (ClassRunResult& result : results.classes) {
        const fs::path folder = learningClassFolder(runFolder, result.stroke);
        int done = 0;
        if (options.resume && isFinishedLearningFolder(folder)) {
            done = config.learning.generations;
        } else if (options.resume) {
            if (const auto state = readLearningCheckpoint(folder)) {
                done = state->population.generation;
            }
        }
        generationsLeft += config.learning.generations - done;
    }
    progress.beginStep(4, kSteps, "learning",
                       std::to_string(classCount) +
                           " classes, Np = " + std::to_string(config.learning.population) +
                           ", G = " + std::to_string(config.learning.generations) +
                           ", l = " + std::to_string(config.learning.samples),
                       generationsLeft);
    const auto writer = makeStrokeWriter(config.learning.writer);
    std::unique_ptr<StrokeTypeCheck> typeCheck;
    const double gammaMm = defaultWritingSetup().mapping.gamma;
    double generationsDone = 0;
    int generationsThisSession = 0;
    for (std::size_t i = 0; i < classCount; ++i) {
        ClassRunResult& result = results.classes[i];
        const std::string id = classId(result.stroke);
        const fs::path folder = learningClassFolder(runFolder, result.stroke);
        if (options.resume && isFinishedLearningFolder(folder)) {
            const auto state = readLearningCheckpoint(folder);
            if (!state || !state->finished()) {
                throw InputError(folder.string() +
                                 ": has quality.json but no finished checkpoint; start the run "
                                 "again without --resume");
            }
            takeLearnState(*state, result);
            result.quality = readLearningQuality(folder);
            result.gallery = readLearningGallery(folder);
            result.learningSeconds = timings.get(id);
            progress.note("learning " + id + ": already finished, kept");
            continue;
        }
        if (stopRequested(options)) {
            return MainJobOutcome::Interrupted;
        }
        StrokeEvaluator evaluator = loadEvaluator(cache.modelPath(result.stroke));
        StrokeLearner learner(learnSettings(config, result.stroke), *writer, evaluator);
        const StrokePriors priors = measureStrokePriors(dataset, result.stroke, gammaMm);
        learner.setGuide({&classifier, &priors});
        std::optional<LearnState> saved;
        if (options.resume && (saved = readLearningCheckpoint(folder))) {
            learner.resume(std::move(*saved));
            progress.note("learning " + id + ": resuming after generation " +
                          std::to_string(learner.state().population.generation));
        } else {
            learner.start();
        }
        const auto begin = std::chrono::steady_clock::now();
        LearningLoop loop;
        loop.checkpointEvery = config.learning.checkpointEvery;
        loop.stop = options.stop;
        loop.onGeneration = [&](const DeLogLine& line) {
            generationsDone += 1;
            ++generationsThisSession;
            progress.update(generationsDone,
                            id + " (" + std::to_string(i + 1) + "/" + std::to_string(classCount) +
                                ") generation " + std::to_string(line.generation) + "/" +
                                std::to_string(config.learning.generations) + ": best " +
                                fixed(line.best, 4) + ", mean " + fixed(line.mean, 4));
            if (options.onGeneration) {
                options.onGeneration(generationsThisSession);
            }
        };
        const bool finished = runLearningGenerations(folder, learner, loop);
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
        if (!finished) {
            timings.add(id, seconds);
            progress.note("learning " + id + ": stopped after generation " +
                          std::to_string(learner.state().population.generation) +
                          " with a checkpoint; continue with --resume");
            return MainJobOutcome::Interrupted;
        }
        if (!typeCheck) {
            typeCheck = std::make_unique<StrokeTypeCheck>(dataset);
        }
        result.quality =
            writeLearningResults(folder, learner, {&classifier, typeCheck.get(), &priors},
                                 config.gallery.count, &result.gallery);
        timings.add(id, seconds);
        takeLearnState(learner.state(), result);
        result.learningSeconds = timings.get(id);
        progress.note("learning " + id + ": final mean " + fixed(result.history.back().mean, 4) +
                      ", best " + fixed(result.bestFitness, 4) + ", recognised " +
                      fixed(result.quality.recognisedAsClass * 100, 0) + " % → " + folder.string());
    }

    progress.beginStep(5, kSteps, "galleries",
                       "styles by k-means, k = " + std::to_string(config.gallery.styles), 0);
    for (ClassRunResult& result : results.classes) {
        if (result.gallery.size() >= static_cast<std::size_t>(config.gallery.styles)) {
            result.styles = findStyleVariants(result.gallery, config.gallery.styles);
        }
    }

    // 6. Renders of the arm writing each class's best stroke (the model's mean trajectory),
    // headless through OSMesa. A renderer failure (no OpenGL 3.3 context on this machine) is
    // reported in the report and does not fail the run: everything else is still worth having.
    if (config.render.enabled) {
        progress.beginStep(6, kSteps, "renders",
                           std::to_string(config.render.width) + "×" +
                               std::to_string(config.render.height) +
                               " at t = " + fixed(config.render.moment, 2),
                           static_cast<double>(classCount));
        render::WritingRenderOptions renderOptions;
        renderOptions.width = config.render.width;
        renderOptions.height = config.render.height;
        for (std::size_t i = 0; i < classCount; ++i) {
            ClassRunResult& result = results.classes[i];
            const fs::path png = out / "renders" / (classId(result.stroke) + ".png");
            try {
                writeColorPngFile(render::renderLearnedStroke(runFolder, result.stroke,
                                                              config.render.moment, renderOptions),
                                  png);
                result.render = png;
                progress.update(static_cast<double>(i + 1),
                                classId(result.stroke) + " → " + png.string());
            } catch (const render::GlError& error) {
                results.renderNote = std::string(
                                         "No render of the arm writing: the 3D renderer "
                                         "could not run here (") +
                                     error.what() + ").";
                progress.note("renders: " + results.renderNote);
                break;
            }
        }
    } else {
        progress.beginStep(6, kSteps, "renders", "off (render.enabled is false)", 0);
        results.renderNote = "Renders of the arm writing were switched off (render.enabled).";
    }

    if (stopRequested(options)) {
        return MainJobOutcome::Interrupted;
    }
    progress.beginStep(7, kSteps, "report", (out / "report.html").string(), 0);
    results.totalSeconds = progress.elapsedSeconds();
    writeRunReport(results, out);
    progress.note("report: " + (out / "report.html").string() + ", " +
                  (out / "summary.json").string() + ", " + (out / "figures").string() + "/");
    return MainJobOutcome::Finished;
}

}  // namespace calligraphy
