// SPDX-License-Identifier: Apache-2.0
#include "session/studio_session.h"

#include <QCoreApplication>
#include <QStandardPaths>
#include <algorithm>
#include <chrono>
#include <exception>
#include <filesystem>
#include <numeric>
#include <string>

#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/random.h"
#include "core/seed_salts.h"
#include "evaluation/model_file.h"
#include "export/gallery_samples.h"
#include "io/image_file.h"
#include "learning/model_gallery.h"
#include "learning/stroke_fitness.h"
#include "learning/stroke_priors.h"
#include "learning/stroke_type_cache.h"
#include "learning/stroke_type_check.h"
#include "learning/studio_project.h"
#include "pipeline/run_folder_contents.h"
#include "pipeline/style_variants.h"
#include "robot/stroke_writer.h"
#include "session/worker_threads.h"
#include "strokes/image_import.h"
#include "strokes/training_sets.h"

namespace calligraphy::ui {

namespace {

using Clock = std::chrono::steady_clock;

QString reasonOf(const std::exception& error) {
    return QString::fromStdString(error.what());
}

// One sample of an individual ω, written: what the Evolution panel shows of it. Its seed is
// apart from the run's own streams, so watching never changes what the run learns.
GrayImage writeOneSample(const StrokeWriter& writer, const std::vector<double>& omega,
                         const LearnSettings& settings, std::uint64_t seed) {
    try {
        Random random(mix64(seed));
        const StrokeTrajectory trajectory =
            sampleTrajectory(decodeTrajectoryModel(omega, trajectoryEncodingFor(settings.fitness)),
                             settings.order, random);
        WrittenStroke written = writer.write(trajectory, seed);
        return written.blank ? GrayImage() : std::move(written.scored);
    } catch (const InputError&) {
        return {};  // an unwritable sample (all points at one place): nothing to show
    }
}

IndividualStroke individual(const StrokeWriter& writer, const LearnState& state, std::size_t index,
                            std::uint64_t seed) {
    return {writeOneSample(writer, state.population.members[index], state.settings, seed),
            state.population.fitness[index]};
}

// The best, median and worst member of the current generation, by the fitness that selected
// them.
void pictureGeneration(const StrokeWriter& writer, const LearnState& state,
                       LearningSnapshot& snapshot) {
    const std::vector<double>& fitness = state.population.fitness;
    if (fitness.empty()) {
        return;
    }
    std::vector<std::size_t> order(fitness.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return fitness[a] > fitness[b]; });
    const std::uint64_t seed = mix64(state.settings.seed ^ 0x5EE5u) ^
                               static_cast<std::uint64_t>(state.population.generation);
    snapshot.best = individual(writer, state, order.front(), seed);
    snapshot.median = individual(writer, state, order[order.size() / 2], seed + 1);
    snapshot.worst = individual(writer, state, order.back(), seed + 2);
}

// The classifier's reading of a run's strokes, beside real strokes' diversity.
StrokeReadout readStrokes(StrokeTypeClassifier& classifier, const std::vector<GrayImage>& images,
                          const StrokePriors& priors) {
    StrokeReadout readout;
    for (const StrokeTypeReading& reading : classifier.read(images)) {
        readout.recognised += reading.stroke == priors.stroke ? 1 : 0;
    }
    readout.count = static_cast<int>(images.size());
    readout.diversity = meanPairwiseDifference(images);
    readout.realDiversity = priors.realDiversity;
    return readout;
}

}  // namespace

StudioSession::StudioSession(const StrokeDataset& dataset, QObject* parent)
    : QObject(parent), dataset_(dataset), workers_(new WorkerThreads(this)) {
    // The practice grader's models are built from the evaluators of the moment.
    connect(this, &StudioSession::evaluatorsChanged, this, [this] { practiceModels_.reset(); });
}

StudioSession::~StudioSession() {
    // No shutDown(): its pending results would be delivered to panels already half gone.
    stopTraining();
    stopLearning();
    workers_->waitForAll();
}

void StudioSession::fail(const QString& what, const QString& reason) {
    emit workFailed(what, reason);
}

// ----- Evaluators -----

bool StudioSession::hasEvaluator(StrokeClass stroke) const {
    return evaluators_.count(stroke) > 0;
}

std::vector<StrokeClass> StudioSession::evaluatorClasses() const {
    std::vector<StrokeClass> classes;
    for (const auto& entry : evaluators_) {
        classes.push_back(entry.first);
    }
    return classes;
}

const TrainingRecord* StudioSession::evaluatorTraining(StrokeClass stroke) const {
    const auto found = evaluators_.find(stroke);
    return found == evaluators_.end() ? nullptr : &found->second.training;
}

void StudioSession::addEvaluator(StrokeEvaluator& evaluator) {
    evaluators_[evaluator.strokeClass()] = {
        std::make_shared<const std::vector<std::uint8_t>>(encodeEvaluator(evaluator)),
        evaluator.training()};
    emit evaluatorsChanged();
}

std::shared_ptr<const std::vector<std::uint8_t>> StudioSession::evaluatorFile(
    StrokeClass stroke) const {
    const auto found = evaluators_.find(stroke);
    if (found == evaluators_.end()) {
        throw InputError("no evaluator for the class " + strokeClassId(stroke) +
                         ": train one in the Evaluator panel first");
    }
    return found->second.file;
}

void StudioSession::trainEvaluators(const std::vector<StrokeClass>& classes,
                                    const TrainingOptions& options, std::size_t imagesPerClass) {
    const QString what = tr("Training the evaluators");
    if (training_) {
        fail(what, tr("Training is already running."));
        return;
    }
    if (classes.empty()) {
        fail(what, tr("Choose at least one stroke class."));
        return;
    }
    auto stop = std::make_shared<std::atomic<bool>>(false);
    training_ = stop;
    trainingOptions_ = options;
    emit trainingStarted();
    const StrokeDataset* dataset = &dataset_;
    workers_->start([this, what, stop, classes, options, imagesPerClass, dataset] {
        bool cancelled = false;
        try {
            for (const StrokeClass stroke : classes) {
                if (*stop) {
                    cancelled = true;
                    break;
                }
                SelectionOptions selection;
                selection.trainSize = imagesPerClass;
                const std::vector<GrayImage> images =
                    renderSamples(*dataset, selectClassSamples(*dataset, stroke, selection).train);
                StrokeEvaluator evaluator(stroke);
                Clock::time_point lastReport{};
                TrainingCallbacks callbacks;
                callbacks.stop = stop.get();
                callbacks.onBatch = [&](int epoch, int batch, int batches) {
                    const Clock::time_point now = Clock::now();
                    if (now - lastReport < std::chrono::milliseconds(kSnapshotIntervalMs) &&
                        batch + 1 < batches) {
                        return;
                    }
                    lastReport = now;
                    post(this, [this, stroke, epoch, batch, batches] {
                        emit trainingProgress(stroke, epoch, batch, batches);
                    });
                };
                callbacks.onEpoch = [&](const EpochRecord& record) {
                    post(this, [this, stroke, record] { emit trainingEpoch(stroke, record); });
                    return true;
                };
                trainEvaluator(evaluator, images, options, callbacks);
                evaluator.training().datasetSource =
                    "embedded dataset (studio, " + std::to_string(images.size()) + " images)";
                cancelled = evaluator.training().cancelled;
                if (evaluator.training().epochsRun > 0) {  // a cancelled one keeps its best epoch
                    auto file = std::make_shared<const std::vector<std::uint8_t>>(
                        encodeEvaluator(evaluator));
                    post(this, [this, stroke, file, record = evaluator.training()] {
                        evaluators_[stroke] = {file, record};
                        emit evaluatorsChanged();
                    });
                }
                if (cancelled) {
                    break;
                }
            }
        } catch (const std::exception& error) {
            post(this, [this, what, reason = reasonOf(error)] { fail(what, reason); });
            cancelled = true;
        }
        post(this, [this, cancelled] {
            training_.reset();
            emit trainingFinished(cancelled);
        });
    });
}

void StudioSession::withEvaluator(const QString& what, StrokeClass stroke,
                                  std::function<void(StrokeEvaluator&)> job) {
    std::shared_ptr<const std::vector<std::uint8_t>> file;
    try {
        file = evaluatorFile(stroke);
    } catch (const InputError& error) {
        fail(what, reasonOf(error));
        return;
    }
    workers_->start([this, what, stroke, file, job = std::move(job)] {
        try {
            StrokeEvaluator evaluator = decodeEvaluator(*file, strokeClassId(stroke) + ".cae");
            job(evaluator);
        } catch (const std::exception& error) {
            post(this, [this, what, reason = reasonOf(error)] { fail(what, reason); });
        }
    });
}

void StudioSession::stopTraining() {
    if (training_) {
        *training_ = true;
    }
}

void StudioSession::inspectEvaluator(StrokeClass stroke, int count) {
    const QString what = tr("Inspecting the evaluator");
    const StrokeDataset* dataset = &dataset_;
    withEvaluator(what, stroke, [this, stroke, count, dataset](StrokeEvaluator& evaluator) {
        std::vector<SampleSpec> test = selectClassSamples(*dataset, stroke).test;
        test.resize(std::min<std::size_t>(test.size(), static_cast<std::size_t>(count)));
        auto inspection = std::make_shared<EvaluatorInspection>();
        inspection->stroke = stroke;
        inspection->inputs = renderSamples(*dataset, test);
        inspection->reconstructions = evaluator.reconstruct(inspection->inputs);
        inspection->scores = evaluator.score(inspection->inputs);
        post(this, [this, inspection] { emit evaluatorInspected(*inspection); });
    });
}

void StudioSession::verifyEvaluator(StrokeClass stroke) {
    const QString what = tr("Verifying the evaluator");
    const StrokeDataset* dataset = &dataset_;
    withEvaluator(what, stroke, [this, dataset](StrokeEvaluator& evaluator) {
        auto verification =
            std::make_shared<ClassVerification>(calligraphy::verifyEvaluator(evaluator, *dataset));
        post(this, [this, verification] { emit evaluatorVerified(*verification); });
    });
}

void StudioSession::scoreImageFile(const QString& path, StrokeClass stroke) {
    const QString what = tr("Scoring %1").arg(path);
    withEvaluator(what, stroke, [this, path, stroke](StrokeEvaluator& evaluator) {
        auto result = std::make_shared<ImageScore>();
        result->path = path;
        result->stroke = stroke;
        result->normalized = importStrokeImage(std::filesystem::path(path.toStdString()));
        result->reconstruction = evaluator.reconstruct({result->normalized}).front();
        result->score = evaluator.score({result->normalized}).front();
        post(this, [this, result] { emit imageScored(*result); });
    });
}

// ----- The stroke-type classifier -----

std::filesystem::path StudioSession::classifierFolder() const {
    const std::lock_guard<std::mutex> lock(classifierMutex_);
    if (!classifierFolder_.empty()) {
        return classifierFolder_;
    }
    return std::filesystem::path(
               QStandardPaths::writableLocation(QStandardPaths::CacheLocation).toStdString()) /
           "stroke-types";
}

void StudioSession::setClassifierFolder(const std::filesystem::path& folder) {
    const std::lock_guard<std::mutex> lock(classifierMutex_);
    classifierFolder_ = folder;
    classifierFile_.reset();
}

std::optional<StrokeTypeClassifier> StudioSession::loadedStrokeTypeClassifier() const {
    std::shared_ptr<const std::vector<std::uint8_t>> file;
    {
        const std::lock_guard<std::mutex> lock(classifierMutex_);
        file = classifierFile_;
    }
    if (!file) {
        return std::nullopt;
    }
    return decodeStrokeTypeClassifier(*file, "the studio's stroke-type classifier");
}

StrokeTypeClassifier StudioSession::strokeTypeClassifier(int run) {
    const std::filesystem::path folder = classifierFolder();
    std::unique_lock<std::mutex> lock(classifierMutex_);
    if (!classifierFile_) {
        // The main job's settings (StrokeTypeTrainingOptions' defaults, seed 1): the studio
        // reads strokes as the report does. The lock is held while it trains, so that two jobs
        // never train it twice.
        StrokeTypeClassifier trained = cachedStrokeTypeClassifier(
            folder, dataset_, StrokeTypeTrainingOptions{}, [this, run](const std::string& text) {
                post(this, [this, run, line = QString::fromStdString(text)] {
                    emit learningNote(run, line);
                });
            });
        classifierFile_ =
            std::make_shared<const std::vector<std::uint8_t>>(encodeStrokeTypeClassifier(trained));
    }
    const auto file = classifierFile_;
    lock.unlock();
    return decodeStrokeTypeClassifier(*file, "the studio's stroke-type classifier");
}

// ----- Learning -----

int StudioSession::startLearning(const LearnSettings& settings) {
    const QString what = tr("Starting the learning run");
    if (isLearning()) {
        fail(what, tr("A learning run is already going; stop it first."));
        return -1;
    }
    try {
        checkLearnSettings(settings);
        evaluatorFile(settings.stroke);
    } catch (const InputError& error) {
        fail(what, reasonOf(error));
        return -1;
    }
    learnSettings_ = settings;
    LearningRun run;
    run.state.settings = settings;
    runs_.push_back(run);
    const int index = static_cast<int>(runs_.size()) - 1;
    launchLearning(index, std::nullopt);
    return index;
}

void StudioSession::continueLearning(int run) {
    const QString what = tr("Continuing the learning run");
    if (isLearning()) {
        fail(what, tr("A learning run is already going; stop it first."));
        return;
    }
    if (run < 0 || run >= static_cast<int>(runs_.size())) {
        fail(what, tr("There is no run %1.").arg(run + 1));
        return;
    }
    const LearnState& state = runs_[static_cast<std::size_t>(run)].state;
    if (state.finished()) {
        fail(what, tr("This run has already run all its generations."));
        return;
    }
    try {
        evaluatorFile(state.settings.stroke);
    } catch (const InputError& error) {
        fail(what, reasonOf(error));
        return;
    }
    // A run stopped before its first generation finished has no population to resume from.
    launchLearning(
        run, state.population.members.empty() ? std::nullopt : std::optional<LearnState>(state));
}

void StudioSession::launchLearning(int run, std::optional<LearnState> resumeFrom) {
    const QString what = tr("Learning");
    const LearnSettings settings = runs_[static_cast<std::size_t>(run)].state.settings;
    const auto file = evaluatorFile(settings.stroke);
    auto control = std::make_shared<LearningControl>();
    learning_ = control;
    activeRun_ = run;
    runs_[static_cast<std::size_t>(run)].running = true;
    emit runsChanged();
    emit learningStarted(run);
    workers_->start([this, what, run, settings, file, control, resumeFrom]() mutable {
        bool finished = false;
        try {
            StrokeEvaluator evaluator =
                decodeEvaluator(*file, strokeClassId(settings.stroke) + ".cae");
            const auto writer = makeStrokeWriter(settings.writer);
            StrokeLearner learner(settings, *writer, evaluator);
            learner.setInterrupt(&control->interrupt);
            // The class fitness learns with the classifier and the class's real-stroke priors;
            // a paper-fitness run is read by the classifier too once one has been loaded.
            std::optional<StrokeTypeClassifier> classifier = settings.fitness == FitnessKind::Class
                                                                 ? strokeTypeClassifier(run)
                                                                 : loadedStrokeTypeClassifier();
            // Measured only where a classifier reads (a second or so of the class's real strokes).
            const StrokePriors priors =
                classifier ? measureStrokePriors(dataset_, settings.stroke) : StrokePriors{};
            if (classifier) {
                learner.setGuide({&*classifier, &priors});
            }
            if (resumeFrom) {
                learner.resume(std::move(*resumeFrom));
            } else {
                learner.start();
            }
            std::vector<DeLogLine> pending;
            Clock::time_point lastReport{}, lastResample{};
            std::uint64_t resamples = 0;
            const auto report = [&](bool force, bool paused) {
                const Clock::time_point now = Clock::now();
                if (!force && now - lastReport < std::chrono::milliseconds(kSnapshotIntervalMs)) {
                    return;
                }
                lastReport = now;
                auto snapshot = std::make_shared<LearningSnapshot>();
                snapshot->run = run;
                snapshot->state = learner.state();
                snapshot->newLines.swap(pending);
                snapshot->paused = paused;
                pictureGeneration(*writer, snapshot->state, *snapshot);
                if (classifier && !snapshot->state.bestSamples.empty()) {
                    snapshot->bestReadout =
                        readStrokes(*classifier, snapshot->state.bestSamples, priors);
                }
                if (now - lastResample >= std::chrono::milliseconds(kResampleIntervalMs) || force) {
                    lastResample = now;
                    snapshot->bestResample =
                        writeOneSample(*writer, snapshot->state.population.bestEver, settings,
                                       mix64(settings.seed ^ seed_salts::kBestSoFar) + resamples++);
                }
                post(this, [this, snapshot] {
                    runs_[static_cast<std::size_t>(snapshot->run)].state = snapshot->state;
                    emit learningProgress(*snapshot);
                });
            };
            report(true, false);
            while (!learner.state().finished()) {
                {
                    std::unique_lock<std::mutex> lock(control->mutex);
                    if (control->paused) {
                        lock.unlock();
                        report(true, true);
                        lock.lock();
                        control->wake.wait(lock, [&] { return !control->paused || control->stop; });
                    }
                }
                if (control->stop) {
                    break;
                }
                try {
                    pending.push_back(learner.step());
                } catch (const GenerationInterrupted&) {
                    continue;  // paused or stopped mid-generation: nothing changed
                }
                report(learner.state().finished(), false);
            }
            finished = learner.state().finished();
            if (!pending.empty()) {
                report(true, false);
            }
        } catch (const std::exception& error) {
            post(this, [this, what, reason = reasonOf(error)] { fail(what, reason); });
        }
        post(this, [this, run, finished] {
            learning_.reset();
            activeRun_ = -1;
            runs_[static_cast<std::size_t>(run)].running = false;
            emit learningEnded(run, finished);
            emit runsChanged();
        });
    });
}

void StudioSession::pauseLearning() {
    if (!learning_) {
        return;
    }
    {
        const std::lock_guard<std::mutex> lock(learning_->mutex);
        learning_->paused = true;
        learning_->interrupt = true;
    }
    emit learningPausedChanged(true);
}

void StudioSession::resumeLearning() {
    if (!learning_) {
        return;
    }
    {
        const std::lock_guard<std::mutex> lock(learning_->mutex);
        learning_->interrupt = false;  // before the worker can see `paused` cleared
        learning_->paused = false;
    }
    learning_->wake.notify_all();
    emit learningPausedChanged(false);
}

void StudioSession::stopLearning() {
    if (!learning_) {
        return;
    }
    {
        const std::lock_guard<std::mutex> lock(learning_->mutex);
        learning_->stop = true;
        learning_->paused = false;
        learning_->interrupt = true;
    }
    learning_->wake.notify_all();
}

bool StudioSession::isPaused() const {
    if (!learning_) {
        return false;
    }
    const std::lock_guard<std::mutex> lock(learning_->mutex);
    return learning_->paused;
}

void StudioSession::resampleBest(int run, std::uint64_t counter) {
    if (run < 0 || run >= static_cast<int>(runs_.size()) ||
        runs_[static_cast<std::size_t>(run)].state.population.bestEver.empty()) {
        return;  // nothing learnt yet: nothing to show
    }
    const LearnState& state = runs_[static_cast<std::size_t>(run)].state;
    const std::vector<double> best = state.population.bestEver;
    const LearnSettings settings = state.settings;
    workers_->start([this, run, counter, best, settings] {
        try {
            const auto writer = makeStrokeWriter(settings.writer);
            auto image = std::make_shared<GrayImage>(
                writeOneSample(*writer, best, settings,
                               mix64(settings.seed ^ seed_salts::kBestSoFar) ^ mix64(counter)));
            post(this, [this, run, image] { emit bestResampled(run, *image); });
        } catch (const std::exception&) {
            // A picture for the eye only: a failure here leaves the previous one on screen.
        }
    });
}

void StudioSession::sampleGallery(int run, std::uint64_t seed, int count) {
    const QString what = tr("Sampling the gallery");
    if (run < 0 || run >= static_cast<int>(runs_.size()) ||
        runs_[static_cast<std::size_t>(run)].state.population.bestEver.empty()) {
        fail(what, tr("That run has no learned model yet."));
        return;
    }
    const LearnState state = runs_[static_cast<std::size_t>(run)].state;
    withEvaluator(
        what, state.settings.stroke, [this, run, seed, count, state](StrokeEvaluator& evaluator) {
            std::optional<StrokeTypeClassifier> classifier =
                state.settings.fitness == FitnessKind::Class ? strokeTypeClassifier(run)
                                                             : loadedStrokeTypeClassifier();
            const StrokePriors priors =
                classifier ? measureStrokePriors(dataset_, state.settings.stroke) : StrokePriors{};
            const auto writer = makeStrokeWriter(state.settings.writer);
            auto sample = std::make_shared<GallerySample>();
            sample->run = run;
            sample->seed = seed;
            sample->model = bestModel(state);
            // Drawn as the learner draws its gallery (engine/export/gallery_samples.h): with the
            // run's own seed these are exactly the strokes of RUN/<class>/gallery.
            LearnedModel learned;
            learned.stroke = state.settings.stroke;
            learned.order = state.settings.order;
            learned.writer = state.settings.writer;
            learned.model = sample->model;
            sample->trajectories = galleryTrajectories(learned, count, seed);
            // Written and scored by the engine's one gallery function, as `--batch learn` and
            // `run` write RUN/<class>/gallery: the same strokes with either writer.
            StrokeFitness fitness(*writer, evaluator, static_cast<int>(sample->model.mean.size()),
                                  1, state.settings.order, state.settings.fitness);
            if (classifier) {
                fitness.setGuide({&*classifier, &priors});
            }
            std::vector<SampleMeasure> measures;
            sample->images = writeModelGallery(fitness, state.population.bestEver, count, seed,
                                               &sample->scores, &measures);
            if (classifier) {
                sample->readout = readStrokes(*classifier, sample->images, priors);
                sample->readout.shapeFidelity = meanShapeFidelity(sample->images, priors);
                sample->readout.roundPenFidelity = priors.brushwork.roundPenFidelity;
                sample->readout.blobs = countInkBlobs(measures, priors);
            }
            // Fig. 11: the same k-means split the main job's report shows (largest style first).
            const std::vector<StyleVariant> styles = findStyleVariants(sample->images, 2);
            sample->variant.assign(sample->images.size(), 0);
            for (std::size_t style = 0; style < styles.size(); ++style) {
                for (const std::size_t member : styles[style].members) {
                    sample->variant[member] = static_cast<int>(style);
                }
            }
            sample->variants = static_cast<int>(styles.size());
            // The learnt styles: ω_Δ's first sample, then one of each variant (as many as the
            // panel shows), drawn as RUN/<class>/styles/ draws them.
            if (!state.styleVariants.empty() && !sample->images.empty()) {
                sample->styleImages.push_back(sample->images.front());
                sample->styles.push_back(styleOfSamples({measures[0]}));
                for (std::size_t v = 0;
                     v < state.styleVariants.size() && v + 1 < kStudioStylesShown; ++v) {
                    const std::vector<GrayImage> one =
                        writeModelGallery(fitness, state.styleVariants[v].model, 1,
                                          styleGallerySeed(seed, v), nullptr, &measures);
                    sample->styleImages.push_back(one.front());
                    sample->styles.push_back(styleOfSamples(measures));
                }
            }
            post(this, [this, sample] { emit galleryReady(*sample); });
        });
}

void StudioSession::exportGallery(GalleryExportKind kind, const GallerySample& sample,
                                  const QString& path) {
    const QString what = tr("Exporting %1").arg(path);
    if (sample.run < 0 || sample.run >= static_cast<int>(runs_.size())) {
        fail(what, tr("There is no run %1.").arg(sample.run + 1));
        return;
    }
    const LearnState state = runs_[static_cast<std::size_t>(sample.run)].state;
    emit exportStarted(path);
    workers_->start([this, what, kind, state, sample, path] {
        try {
            writeGalleryExport(kind, state, sample, path);
            post(this, [this, path] { emit exported(path); });
        } catch (const std::exception& error) {
            post(this, [this, what, reason = reasonOf(error)] { fail(what, reason); });
        }
    });
}

// ----- Project -----

bool StudioSession::claimProjectFolder(const QString& folder, const QString& what) {
    const std::filesystem::path path = folder.toStdString();
    if (projectLock_ && projectLock_->file().parent_path() == path) {
        return true;
    }
    try {
        projectLock_ = std::make_unique<FolderLock>(path, "project folder");
        removeStaleTemporaries(path);  // what a killed studio left half-written
        return true;
    } catch (const std::exception& error) {
        fail(what, reasonOf(error));
        return false;
    }
}

void StudioSession::saveProject(const QString& folder, bool wait) {
    const QString what = tr("Saving the project");
    if (!claimProjectFolder(folder, what)) {
        return;
    }
    auto contents = std::make_shared<StudioProject>();
    for (const auto& [stroke, entry] : evaluators_) {
        contents->evaluators[stroke] = entry.file;
    }
    for (const LearningRun& run : runs_) {
        contents->runs.push_back(run.state);
    }
    contents->learnSettings = learnSettings_;
    contents->trainingOptions = trainingOptions_;
    contents->practice = practice_;
    projectFolder_ = folder;
    if (wait) {
        try {
            writeStudioProject(folder.toStdString(), *contents);
            emit projectSaved(folder);
        } catch (const std::exception& error) {
            fail(what, reasonOf(error));
        }
        return;
    }
    workers_->start([this, what, folder, contents] {
        try {
            writeStudioProject(folder.toStdString(), *contents);
            post(this, [this, folder] { emit projectSaved(folder); });
        } catch (const std::exception& error) {
            post(this, [this, what, reason = reasonOf(error)] { fail(what, reason); });
        }
    });
}

void StudioSession::openProject(const QString& folder) {
    const QString what = tr("Opening the project");
    if (isLearning() || isTraining()) {
        fail(what, tr("Stop the training or learning first."));
        return;
    }
    // A folder that is not there is for readStudioProject to name; an existing one is claimed.
    if (std::filesystem::is_directory(folder.toStdString()) && !claimProjectFolder(folder, what)) {
        return;
    }
    workers_->start([this, what, folder] {
        try {
            adoptContents(what, folder, readStudioProject(folder.toStdString()), true);
        } catch (const std::exception& error) {
            post(this, [this, what, reason = reasonOf(error)] { fail(what, reason); });
        }
    });
}

void StudioSession::openRunFolder(const QString& folder) {
    const QString what = tr("Opening the run folder");
    if (isLearning() || isTraining()) {
        fail(what, tr("Stop the training or learning first."));
        return;
    }
    // A `learn` folder holds no evaluators (they were --models): the session's own stay, so
    // that its runs can be continued.
    std::map<StrokeClass, std::shared_ptr<const std::vector<std::uint8_t>>> current;
    for (const auto& [stroke, entry] : evaluators_) {
        current[stroke] = entry.file;
    }
    workers_->start([this, what, folder, current, practice = practice_] {
        try {
            const RunFolderContents run = readRunFolder(folder.toStdString());
            StudioProject contents;
            for (const auto& [stroke, file] : run.evaluators) {
                contents.evaluators[stroke] =
                    std::make_shared<const std::vector<std::uint8_t>>(readFileBytes(file));
            }
            if (run.evaluators.empty()) {
                contents.evaluators = current;
            }
            contents.runs = run.runs;
            contents.learnSettings = run.runs.empty() ? learnSettings_ : run.runs.back().settings;
            contents.trainingOptions = trainingOptions_;
            contents.practice = practice;  // a run folder holds no practice: the session's stays
            adoptContents(what, folder, std::move(contents), false);
        } catch (const std::exception& error) {
            post(this, [this, what, reason = reasonOf(error)] { fail(what, reason); });
        }
    });
}

void StudioSession::adoptContents(const QString& what, const QString& folder, StudioProject read,
                                  bool isProject) {
    auto contents = std::make_shared<StudioProject>(std::move(read));
    // Training records are read here, off the GUI thread (decoding validates too).
    auto records = std::make_shared<std::map<StrokeClass, TrainingRecord>>();
    for (const auto& [stroke, file] : contents->evaluators) {
        (*records)[stroke] = decodeEvaluator(*file, strokeClassId(stroke) + ".cae").training();
    }
    post(this, [this, what, folder, contents, records, isProject] {
        if (isLearning() || isTraining()) {
            fail(what, tr("Stop the training or learning first."));
            return;
        }
        evaluators_.clear();
        for (const auto& [stroke, file] : contents->evaluators) {
            evaluators_[stroke] = {file, records->at(stroke)};
        }
        runs_.clear();
        for (const LearnState& state : contents->runs) {
            runs_.push_back({state, false});
        }
        learnSettings_ = contents->learnSettings;
        trainingOptions_ = contents->trainingOptions;
        practice_ = contents->practice;
        practiceSittingOpen_ = false;  // the next attempt starts a sitting of its own
        if (isProject) {
            projectFolder_ = folder;
        }
        emit evaluatorsChanged();
        emit runsChanged();
        emit practiceChanged();
        emit projectOpened(folder);
    });
}

void StudioSession::shutDown() {
    stopTraining();
    stopLearning();
    workers_->waitForAll();
    // The workers' last queued calls (run ended, evaluator trained) are still pending: deliver
    // them now, so a run stopped by closing the window is saved with its latest state.
    QCoreApplication::sendPostedEvents(this);
}

}  // namespace calligraphy::ui
