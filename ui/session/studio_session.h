// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <QObject>
#include <QString>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include "characters/character_models.h"
#include "core/folder_lock.h"
#include "evaluation/evaluator_training.h"
#include "evaluation/stroke_type_classifier.h"
#include "evaluation/verification.h"
#include "learning/practice_log.h"
#include "learning/stroke_learner.h"
#include "learning/studio_project.h"
#include "session/gallery_export.h"
#include "session/session_results.h"
#include "strokes/stroke_dataset.h"

namespace calligraphy::ui {

class WorkerThreads;
struct PracticeModels;

/// Pause and stop requests shared between the GUI thread and a learning worker.
struct LearningControl {
    std::atomic<bool> stop{false};
    /// Raised by pause and stop: abandons the generation being written (it is redone
    /// identically on resume), so both answer within a stroke or two even with the simulated
    /// writer's seconds-long generations.
    std::atomic<bool> interrupt{false};
    std::mutex mutex;
    std::condition_variable wake;
    bool paused = false;  ///< guarded by mutex
};

/// The studio's engine state and the one door the panels use to reach the engine.
///
/// Owns the trained evaluators (as encoded model files: immutable, so every job decodes its
/// own copy and none shares a network that is not thread-safe), the learning runs (their
/// state, checkpoint-able at any moment) and the settings last used. Every long piece of work —
/// training, learning, verification, scoring, sampling a gallery, saving or opening a project —
/// runs on a worker thread (WorkerThreads); results and progress come back as queued calls on
/// the GUI thread and leave as the signals below. Learning progress is throttled to
/// kSnapshotInterval; training progress likewise. A worker's exception reaches workFailed.
///
/// Pause, resume and stop take effect between generations (a generation at the paper's
/// settings takes well under a second with the kinematic writer; with the simulated one, a
/// few seconds).
class StudioSession : public QObject {
    Q_OBJECT

  public:
    static constexpr int kSnapshotIntervalMs = 40;   ///< 25 reports a second at most
    static constexpr int kResampleIntervalMs = 250;  ///< the best stroke, 4 fresh samples a second

    /// `dataset` must outlive the session.
    explicit StudioSession(const StrokeDataset& dataset, QObject* parent = nullptr);
    /// Stops every worker and waits for it.
    ~StudioSession() override;

    const StrokeDataset& dataset() const { return dataset_; }

    // ----- Evaluators -----
    bool hasEvaluator(StrokeClass stroke) const;
    std::vector<StrokeClass> evaluatorClasses() const;
    /// The training record of a class's evaluator (epochs, losses); null when there is none.
    const TrainingRecord* evaluatorTraining(StrokeClass stroke) const;
    /// Adds (or replaces) a class's evaluator; emits evaluatorsChanged.
    void addEvaluator(StrokeEvaluator& evaluator);
    /// The .cae bytes of a class's evaluator; InputError when there is none.
    std::shared_ptr<const std::vector<std::uint8_t>> evaluatorFile(StrokeClass stroke) const;

    /// Trains one evaluator per class, one class after another, on `imagesPerClass` of the
    /// class's training images (the paper's 500 by default; fewer for a quick try).
    void trainEvaluators(const std::vector<StrokeClass>& classes, const TrainingOptions& options,
                         std::size_t imagesPerClass = 500);
    void stopTraining();
    bool isTraining() const { return training_ != nullptr; }

    /// `count` test strokes of the class beside their reconstructions → evaluatorInspected.
    void inspectEvaluator(StrokeClass stroke, int count);
    /// §4.2's graded test strokes scored → evaluatorVerified.
    void verifyEvaluator(StrokeClass stroke);
    /// A user's picture scored against a class → imageScored.
    void scoreImageFile(const QString& path, StrokeClass stroke);

    // ----- Learning -----
    /// Starts a new run (an evaluator for the class must exist); returns its index. One run
    /// learns at a time.
    int startLearning(const LearnSettings& settings);
    /// Continues a stopped, unfinished run from its state (as a checkpoint resumes).
    void continueLearning(int run);
    void pauseLearning();
    void resumeLearning();
    void stopLearning();
    bool isLearning() const { return activeRun_ >= 0; }

    /// The stroke-type classifier the class fitness learns with and the panels read
    /// strokes by. Worker threads only: the first call loads it from `classifierFolder()` or
    /// trains it there (≈ 17 s on two cores, told through learningNote); each caller decodes
    /// its own copy, for the classifier is not thread-safe.
    StrokeTypeClassifier strokeTypeClassifier(int run);
    /// The classifier if one was loaded or trained already, else nothing (never trains).
    std::optional<StrokeTypeClassifier> loadedStrokeTypeClassifier() const;
    /// Where the classifier is cached between sessions: the user's cache folder
    /// (QStandardPaths::CacheLocation)/stroke-types; setClassifierFolder changes it (tests).
    std::filesystem::path classifierFolder() const;
    void setClassifierFolder(const std::filesystem::path& folder);
    bool isPaused() const;
    int activeRun() const { return activeRun_; }
    const std::vector<LearningRun>& runs() const { return runs_; }

    /// One fresh sample of a run's best model so far, written → bestResampled. For the
    /// Evolution panel's "best so far" view when generations are slower than its pace.
    void resampleBest(int run, std::uint64_t counter);

    /// `count` samples of a run's best model with this seed → galleryReady.
    void sampleGallery(int run, std::uint64_t seed, int count = 25);
    /// Writes an export of the sample's run (gallery_export.h) → exported or workFailed.
    void exportGallery(GalleryExportKind kind, const GallerySample& sample, const QString& path);

    // ----- Whole characters (studio_session_characters.cpp) -----
    /// The learnt model of each class from this session's runs (the latest run of the class
    /// that has one); classes without a run are absent.
    CharacterModels sessionCharacterModels() const;
    /// Composes, writes and measures the request's text on a worker → charactersWritten, or
    /// workFailed naming what is wrong (a character not in the data, a class without a model).
    void writeCharacters(const CharacterRequest& request);

    // ----- Practice (studio_session_practice.cpp) -----
    /// Grades a student's stroke on a worker with the engine's grader (grading/stroke_grade.h)
    /// and this session's evaluators (and the stroke-type classifier when one has been loaded
    /// or is in the cache folder; it is never trained for this) → practiceGraded, or workFailed
    /// for bad points. Without an evaluator of the type, the median check alone decides.
    void gradePractice(const PracticeRequest& request);
    /// The student the next attempts are written down for (a new name starts a new sitting).
    void setPracticeStudent(const QString& name);
    QString practiceStudent() const;
    /// Appends an attempt to the current sitting (started, with today's date, by the first).
    void recordPracticeAttempt(PracticeAttempt attempt);
    /// Every sitting, oldest first: the project's and this session's.
    const std::vector<PracticeSession>& practiceSessions() const { return practice_; }
    /// Seconds since this studio's practice clock started (attempts' times are on it).
    double practiceSeconds() const;

    // ----- Settings and the project -----
    const LearnSettings& learnSettings() const { return learnSettings_; }
    void setLearnSettings(const LearnSettings& settings) { learnSettings_ = settings; }
    const TrainingOptions& trainingOptions() const { return trainingOptions_; }
    void setTrainingOptions(const TrainingOptions& options) { trainingOptions_ = options; }

    /// The folder the project was last saved to or opened from (empty: never saved).
    const QString& projectFolder() const { return projectFolder_; }
    /// Saves on a worker → projectSaved or workFailed. `wait` writes it on the calling thread
    /// instead (closing the window, after shutDown).
    void saveProject(const QString& folder, bool wait = false);
    /// Opens on a worker; the session's evaluators, runs and settings are replaced when it has
    /// been read completely → projectOpened. Refused while anything is training or learning.
    void openProject(const QString& folder);
    /// Opens what `--batch run --out DIR` or `--batch learn --out RUN` wrote (pipeline/
    /// run_folder_contents.h) on a worker: its evaluators and every class's run (from its
    /// checkpoint, so an unfinished one can be continued) replace the session's → projectOpened.
    /// The project folder stays as it was (saving asks for one). Refused while anything is
    /// training or learning.
    void openRunFolder(const QString& folder);

    /// Reports a failure of work done outside the session's workers (a panel's own) the same
    /// way: workFailed.
    void reportFailure(const QString& what, const QString& reason) {
        emit workFailed(what, reason);
    }

    /// Stops training and learning and waits for every worker (closing the window). A stopped
    /// run keeps its state and can be continued.
    void shutDown();

  signals:
    void evaluatorsChanged();
    void trainingStarted();
    void trainingProgress(calligraphy::StrokeClass stroke, int epoch, int batch, int batches);
    void trainingEpoch(calligraphy::StrokeClass stroke, const calligraphy::EpochRecord& record);
    void trainingFinished(bool cancelled);
    void evaluatorInspected(const calligraphy::ui::EvaluatorInspection& inspection);
    void evaluatorVerified(const calligraphy::ClassVerification& verification);
    void imageScored(const calligraphy::ui::ImageScore& score);

    void runsChanged();
    void learningStarted(int run);
    void learningProgress(const calligraphy::ui::LearningSnapshot& snapshot);
    void learningPausedChanged(bool paused);
    /// `finished`: all G generations ran; otherwise it was stopped (and can be continued).
    void learningEnded(int run, bool finished);
    /// A line of what a run is doing besides generations (training the stroke-type classifier).
    void learningNote(int run, const QString& text);
    void galleryReady(const calligraphy::ui::GallerySample& sample);
    void charactersWritten(const calligraphy::ui::WrittenText& text);
    void practiceGraded(const calligraphy::ui::PracticeGrade& grade);
    /// An attempt was added to practiceSessions() (or a project replaced them).
    void practiceChanged();
    void bestResampled(int run, const calligraphy::GrayImage& image);
    void exportStarted(const QString& path);
    void exported(const QString& path);

    void projectSaved(const QString& folder);
    void projectOpened(const QString& folder);
    /// A worker failed: `what` names the work, `reason` is the engine's message.
    void workFailed(const QString& what, const QString& reason);

  private:
    struct EvaluatorEntry {
        std::shared_ptr<const std::vector<std::uint8_t>> file;
        TrainingRecord training;
    };

    void launchLearning(int run, std::optional<LearnState> resumeFrom);
    void fail(const QString& what, const QString& reason);
    /// On a worker: decodes `contents`' evaluators, then on the GUI thread replaces the
    /// session's evaluators, runs and settings with them (a project's folder becomes the
    /// project folder).
    void adoptContents(const QString& what, const QString& folder, StudioProject contents,
                       bool isProject);
    /// Runs `job` on a worker with its own decoded copy of the class's evaluator; a missing
    /// evaluator, or an exception from the job, reaches the user as `what` failing.
    void withEvaluator(const QString& what, StrokeClass stroke,
                       std::function<void(StrokeEvaluator&)> job);

    const StrokeDataset& dataset_;
    std::map<StrokeClass, EvaluatorEntry> evaluators_;
    std::vector<LearningRun> runs_;
    LearnSettings learnSettings_;
    mutable std::mutex classifierMutex_;
    /// The classifier as its encoded file, decoded afresh by each job (as the evaluators are).
    std::shared_ptr<const std::vector<std::uint8_t>> classifierFile_;  ///< guarded by the mutex
    std::filesystem::path classifierFolder_;                           ///< guarded by the mutex
    TrainingOptions trainingOptions_;
    QString projectFolder_;
    /// The lock on the project folder this studio has open or saved (core/folder_lock.h): a
    /// second studio (or a second window) writing the same project is refused.
    std::unique_ptr<FolderLock> projectLock_;
    bool claimProjectFolder(const QString& folder, const QString& what);

    /// The practice grader's models, built once from the evaluators and kept (their real
    /// strokes' reference scores take a second to work out); dropped when the evaluators change.
    std::shared_ptr<PracticeModels> practiceModels_;
    std::vector<PracticeSession> practice_;
    bool practiceSittingOpen_ = false;  ///< the last sitting is this studio's own
    QString practiceStudent_;
    std::chrono::steady_clock::time_point practiceClock_ = std::chrono::steady_clock::now();

    std::shared_ptr<std::atomic<bool>> training_;  ///< the stop flag of the training job
    std::shared_ptr<LearningControl> learning_;
    int activeRun_ = -1;
    WorkerThreads* workers_ = nullptr;
};

}  // namespace calligraphy::ui
