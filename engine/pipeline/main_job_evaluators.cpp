// SPDX-License-Identifier: Apache-2.0
// Steps 1 and 2 of the main job: the dataset, the evaluators (cached or trained) and the
// stroke-type classifier.

#include <filesystem>
#include <mutex>
#include <vector>

#include "characters/character_text.h"
#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/parallel.h"
#include "core/run_folder_layout.h"
#include "evaluation/model_file.h"
#include "learning/stroke_type_cache.h"
#include "learning/stroke_type_training.h"
#include "pipeline/main_job_steps.h"
#include "strokes/dataset_file.h"
#include "strokes/training_sets.h"

namespace calligraphy {

namespace fs = std::filesystem;

namespace {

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

enum class Trained { Yes, Failed, Interrupted };

// parallelFor's cost of one item: a whole evaluator's training always pays for a thread.
constexpr std::size_t kWholeTraining = std::size_t{1} << 40;

// Trains the class's evaluator into the cache. Runs beside other classes' training: what it
// shares with them (the progress, the count of epochs, the cache folder, the class's failure
// note) it touches under `shared`.
Trained trainOne(MainJobContext& job, ClassRunResult& result, std::size_t index, std::size_t count,
                 double& epochsDone, std::mutex& shared) {
    const StrokeClass stroke = result.stroke;
    const std::string id = strokeClassId(stroke);
    try {
        const std::vector<GrayImage> images =
            renderSamples(*job.dataset, selectClassSamples(*job.dataset, stroke).train);
        StrokeEvaluator evaluator(stroke);
        TrainingCallbacks callbacks;
        callbacks.stop = job.options.stop;
        callbacks.onEpoch = [&](const EpochRecord& epoch) {
            const std::lock_guard<std::mutex> lock(shared);
            epochsDone += 1;
            job.progress.update(
                epochsDone, id + " (" + std::to_string(index + 1) + "/" + std::to_string(count) +
                                ") epoch " + std::to_string(epoch.epoch) + "/" +
                                std::to_string(job.training.maxEpochs) + ": validation loss " +
                                fixedDigits(epoch.validationLoss, 3));
            return true;
        };
        trainEvaluator(evaluator, images, job.training, callbacks);
        if (evaluator.training().cancelled || job.stopRequested()) {
            return Trained::Interrupted;  // a half-trained evaluator is not cached
        }
        const std::lock_guard<std::mutex> lock(shared);
        job.progress.skip(job.training.maxEpochs - evaluator.training().epochsRun);
        evaluator.training().datasetSource =
            job.config.dataset + " (" + job.results.datasetProvenance + ")";
        job.cache->store(evaluator);
        job.progress.note("evaluator " + id + ": " +
                          std::to_string(evaluator.training().epochsRun) + " epochs → " +
                          job.cache->modelPath(stroke).string());
        return Trained::Yes;
    } catch (const std::exception& error) {
        const std::lock_guard<std::mutex> lock(shared);
        job.fail(result, "evaluator training", error.what());
        return Trained::Failed;
    }
}

}  // namespace

void loadDatasetStep(MainJobContext& job) {
    const RunConfig& config = job.config;
    job.progress.beginStep(1, kMainJobSteps, "dataset", config.dataset, 0);
    if (config.dataset != "embedded") {
        job.storage = loadDatasetFile(config.dataset);
    }
    job.dataset = config.dataset == "embedded" ? &defaultDataset() : &job.storage;
    job.results.dataset = identifyDataset(config.dataset);
    job.results.datasetProvenance = provenanceLine(*job.dataset);
    for (const StrokeClass stroke : config.classes) {
        try {  // a type too rare to learn is the configuration's error, too
            requireLearnable(*job.dataset, stroke);
        } catch (const InputError& error) {
            throw InputError(std::string("config classes: ") + error.what());
        }
    }
    if (config.characters.enabled) {
        // A showcase text the data cannot write is the configuration's error: say so now, not
        // after an hour of learning.
        try {
            job.results.characters.showcase =
                parseCharacterText(*job.dataset, config.characters.text);
        } catch (const InputError& error) {
            throw InputError(std::string("config characters.text: ") + error.what());
        }
    }
    job.progress.note("dataset: " + std::to_string(job.dataset->characters().size()) +
                      " characters, " + std::to_string(job.dataset->strokeCount()) + " strokes (" +
                      job.results.datasetProvenance + ")");
}

fs::path evaluatorCacheRoot(const RunConfig& config, const MainJobOptions& options) {
    return !options.cache.empty()            ? options.cache
           : !config.evaluator.cache.empty() ? fs::path(config.evaluator.cache)
                                             : RunFolderLayout(options.out).evaluators();
}

void openEvaluatorCache(MainJobContext& job) {
    job.training = trainingOptions(job.config);
    job.results.cacheKey = evaluatorCacheKey(job.results.dataset, job.training);
    job.cache = std::make_unique<EvaluatorCache>(evaluatorCacheRoot(job.config, job.options),
                                                 job.results.cacheKey);
    job.results.cacheFolder = job.cache->folder();
}

bool trainEvaluatorsStep(MainJobContext& job) {
    openEvaluatorCache(job);
    const std::size_t classCount = job.results.classes.size();
    job.cached.resize(classCount);
    std::vector<std::size_t> toTrain;
    for (std::size_t i = 0; i < classCount; ++i) {
        job.cached[i] = job.cache->find(job.results.classes[i].stroke);
        if (!job.cached[i]) {
            toTrain.push_back(i);
        }
    }
    job.progress.beginStep(2, kMainJobSteps, "evaluators",
                           std::to_string(classCount - toTrain.size()) + " of " +
                               std::to_string(classCount) + " cached in " +
                               job.cache->folder().string(),
                           static_cast<double>(toTrain.size()) * job.training.maxEpochs);
    // The classes train side by side, one per worker thread: at a batch of 64 images the
    // products are too small to keep two cores busy on one class. Training is a function of
    // the class's images and the seed alone, never of the thread count, so the evaluators are
    // the same, byte for byte, as trained one after another (tested).
    double epochsDone = 0;
    std::mutex shared;
    std::vector<Trained> outcomes(toTrain.size(), Trained::Interrupted);
    parallelFor(
        toTrain.size(),
        [&](std::size_t k) {
            if (!job.stopRequested()) {
                outcomes[k] = trainOne(job, job.results.classes[toTrain[k]], k, toTrain.size(),
                                       epochsDone, shared);
            }
        },
        kWholeTraining);
    for (std::size_t k = 0; k < toTrain.size(); ++k) {
        if (outcomes[k] == Trained::Interrupted) {
            return false;
        }
        if (outcomes[k] == Trained::Yes) {
            job.trained.push_back(job.results.classes[toTrain[k]].stroke);
        }
    }
    // Trained in this run, by calligraphy-mpi's ranks before this step: not the cache's.
    for (const StrokeClass stroke : job.options.evaluatorsTrainedElsewhere) {
        job.trained.push_back(stroke);
    }
    return true;
}

// The stroke-type classifier: the class fitness learns with it and every gallery is judged by
// it. Cached beside the evaluators (the same data and seed make the same classifier). Not a
// class's failure: without it no class can learn, so an error here ends the job.
StrokeTypeTrainingOptions classifierTrainingOptions(const RunConfig& config) {
    StrokeTypeTrainingOptions options;
    options.seed = config.seed;
    options.epochs = config.classifier.epochs;
    options.perLabel = static_cast<std::size_t>(config.classifier.perType);
    options.fakes = static_cast<std::size_t>(config.classifier.fakes);
    return options;
}

bool trainClassifierStep(MainJobContext& job) {
    job.classifier = cachedStrokeTypeClassifier(
        job.cache->folder(), *job.dataset, classifierTrainingOptions(job.config),
        [&](const std::string& text) { job.progress.note(text); }, job.options.stop);
    return !job.stopRequested();
}

}  // namespace calligraphy
