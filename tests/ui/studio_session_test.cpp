// SPDX-License-Identifier: Apache-2.0
// The session object: training an evaluator on a worker, a small learning run that reports
// generations and answers pause, resume and stop, its continuation, the gallery's samples, and a
// project that saves and reopens with everything in it.

#include <gtest/gtest.h>

#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>
#include <chrono>
#include <filesystem>

#include "evaluation/stroke_type_classifier.h"
#include "export/gallery_samples.h"
#include "learning/learned_model.h"
#include "learning/learning_run_folder.h"
#include "learning/stroke_learner.h"
#include "robot/stroke_writer.h"
#include "session/studio_session.h"
#include "strokes/dataset_file.h"
#include "tiny_evaluator.h"
#include "ui_test_application.h"

namespace calligraphy::ui {
namespace {

using Clock = std::chrono::steady_clock;

LearnSettings smallRun(int generations) {
    LearnSettings settings;
    settings.fitness = FitnessKind::Paper;  // no stroke-type classifier to train: quick
    settings.stroke = StrokeClass::Heng;
    settings.generations = generations;
    settings.populationSize = 8;
    settings.samples = 2;
    settings.seed = 7;
    return settings;
}

std::unique_ptr<StudioSession> sessionWithEvaluator() {
    test::uiTestApplication();
    auto session = std::make_unique<StudioSession>(defaultDataset());
    StrokeEvaluator evaluator = test::tinyEvaluator();
    session->addEvaluator(evaluator);
    return session;
}

int lastGeneration(const StudioSession& session, int run) {
    return session.runs()[static_cast<std::size_t>(run)].state.population.generation;
}

TEST(StudioSessionTest, TrainsAnEvaluatorOnAWorkerAndReportsEachEpoch) {
    test::uiTestApplication();
    StudioSession session(defaultDataset());
    int epochs = 0;
    QObject::connect(&session, &StudioSession::trainingEpoch,
                     [&](StrokeClass, const EpochRecord&) { ++epochs; });
    QSignalSpy finished(&session, &StudioSession::trainingFinished);
    TrainingOptions options;
    options.maxEpochs = 2;
    options.patience = 5;
    const Clock::time_point begin = Clock::now();
    session.trainEvaluators({StrokeClass::Na}, options, 20);
    // The call returns at once: the work is on a worker thread.
    EXPECT_LT(Clock::now() - begin, std::chrono::milliseconds(200));
    EXPECT_TRUE(session.isTraining());
    ASSERT_TRUE(finished.wait(60000));
    EXPECT_FALSE(finished.front().front().toBool());  // not cancelled
    EXPECT_EQ(epochs, 2);
    ASSERT_TRUE(session.hasEvaluator(StrokeClass::Na));
    EXPECT_EQ(session.evaluatorTraining(StrokeClass::Na)->epochsRun, 2);
    EXPECT_FALSE(session.isTraining());
}

TEST(StudioSessionTest, ALearningRunReportsPausesResumesStopsAndContinues) {
    const auto session = sessionWithEvaluator();
    int generationsReported = 0;
    QObject::connect(session.get(), &StudioSession::learningProgress,
                     [&](const LearningSnapshot& snapshot) {
                         generationsReported += static_cast<int>(snapshot.newLines.size());
                     });
    QSignalSpy ended(session.get(), &StudioSession::learningEnded);
    const int run = session->startLearning(smallRun(100000));
    ASSERT_EQ(run, 0);
    EXPECT_TRUE(session->isLearning());
    ASSERT_TRUE(QTest::qWaitFor([&] { return generationsReported >= 5; }, 20000));

    session->pauseLearning();
    EXPECT_TRUE(session->isPaused());
    QTest::qWait(300);  // the generation under way when pausing still finishes
    const int atPause = lastGeneration(*session, run);
    QTest::qWait(400);
    EXPECT_EQ(lastGeneration(*session, run), atPause) << "a paused run went on";

    session->resumeLearning();
    ASSERT_TRUE(
        QTest::qWaitFor([&] { return lastGeneration(*session, run) > atPause + 2; }, 20000));

    const Clock::time_point stopAt = Clock::now();
    session->stopLearning();
    ASSERT_TRUE(ended.wait(5000));
    EXPECT_LT(Clock::now() - stopAt, std::chrono::seconds(1)) << "stop must answer within a second";
    EXPECT_FALSE(ended.front().at(1).toBool());  // stopped, not finished
    EXPECT_FALSE(session->isLearning());
    const LearnState& stopped = session->runs().front().state;
    EXPECT_EQ(static_cast<int>(stopped.history.size()), stopped.population.generation);
    EXPECT_EQ(generationsReported, stopped.population.generation);

    const int before = stopped.population.generation;
    session->continueLearning(run);
    ASSERT_TRUE(QTest::qWaitFor([&] { return lastGeneration(*session, run) > before + 2; }, 20000));
    session->stopLearning();
    ASSERT_TRUE(ended.wait(5000));
    const LearnState& continued = session->runs().front().state;
    ASSERT_GT(continued.population.generation, before);
    for (int g = 0; g < continued.population.generation; ++g) {
        EXPECT_EQ(continued.history[static_cast<std::size_t>(g)].generation, g + 1);
    }
}

TEST(StudioSessionTest, AFinishedRunIsSampledIntoAGalleryWithVariants) {
    const auto session = sessionWithEvaluator();
    QSignalSpy ended(session.get(), &StudioSession::learningEnded);
    const int run = session->startLearning(smallRun(6));
    ASSERT_TRUE(ended.wait(30000));
    EXPECT_TRUE(ended.front().at(1).toBool());
    EXPECT_TRUE(session->runs()[0].state.finished());
    EXPECT_EQ(session->runs()[0].state.stages.size(), static_cast<std::size_t>(kLearningStages));

    // "Best so far", written afresh on a worker whatever the generations' pace.
    std::optional<GrayImage> resampled;
    QObject::connect(session.get(), &StudioSession::bestResampled,
                     [&](int, const GrayImage& image) { resampled = image; });
    session->resampleBest(run, 1);
    ASSERT_TRUE(QTest::qWaitFor([&] { return resampled.has_value(); }, 20000));
    EXPECT_EQ(resampled->width, 28);

    std::optional<GallerySample> gallery;
    QObject::connect(session.get(), &StudioSession::galleryReady,
                     [&](const GallerySample& sample) { gallery = sample; });
    session->sampleGallery(run, 11);
    ASSERT_TRUE(QTest::qWaitFor([&] { return gallery.has_value(); }, 20000));
    ASSERT_EQ(gallery->images.size(), 25u);
    ASSERT_EQ(gallery->scores.size(), 25u);
    ASSERT_EQ(gallery->variant.size(), 25u);
    EXPECT_EQ(gallery->trajectories.front().points.size(), 6u);
    // Drawn as the learner and `--batch export` draw the gallery: the same seed, the same strokes.
    const LearnState& state = session->runs()[0].state;
    const std::vector<StrokeTrajectory> expected = galleryTrajectories(
        parseLearnedModelJson(trajectoryModelJson(state), "model.json"), 25, 11);
    ASSERT_EQ(expected.size(), 25u);
    for (std::size_t i = 0; i < expected.size(); ++i) {
        for (std::size_t t = 0; t < expected[i].points.size(); ++t) {
            EXPECT_EQ(gallery->trajectories[i].points[t].x, expected[i].points[t].x);
            EXPECT_EQ(gallery->trajectories[i].points[t].pressure, expected[i].points[t].pressure);
        }
    }
    for (const double score : gallery->scores) {
        EXPECT_GE(score, 0.0);
        EXPECT_LE(score, 1.0);
    }
}

// The class fitness in the studio: the first run trains the stroke-type classifier
// once and caches it, the run learns the path model with it, and the Evolution panel's live
// reading and the gallery's say how many strokes the classifier takes for the class. A second
// session finds the cached classifier instead of training it again.
TEST(StudioSessionTest, AClassFitnessRunTrainsTheClassifierOnceAndReadsItsStrokes) {
    QTemporaryDir cache;
    ASSERT_TRUE(cache.isValid());
    LearnSettings settings = smallRun(3);
    settings.fitness = FitnessKind::Class;
    const auto learnOnce = [&](QStringList& notes, StrokeReadout& live) {
        const auto session = sessionWithEvaluator();
        session->setClassifierFolder(cache.path().toStdString());
        QObject::connect(session.get(), &StudioSession::learningNote,
                         [&](int, const QString& text) { notes << text; });
        QObject::connect(session.get(), &StudioSession::learningProgress,
                         [&](const LearningSnapshot& snapshot) {
                             if (snapshot.bestReadout.count > 0) {
                                 live = snapshot.bestReadout;
                             }
                         });
        QSignalSpy ended(session.get(), &StudioSession::learningEnded);
        QSignalSpy failed(session.get(), &StudioSession::workFailed);
        const int run = session->startLearning(settings);
        EXPECT_TRUE(ended.wait(240000));
        EXPECT_TRUE(failed.isEmpty())
            << (failed.isEmpty() ? "" : failed.front().at(1).toString().toStdString());
        const LearnState& state = session->runs()[0].state;
        EXPECT_TRUE(state.finished());
        EXPECT_EQ(bestModel(state).encoding, TrajectoryEncoding::Path);
        std::optional<GallerySample> gallery;
        QObject::connect(session.get(), &StudioSession::galleryReady,
                         [&](const GallerySample& sample) { gallery = sample; });
        session->sampleGallery(run, 11);
        EXPECT_TRUE(QTest::qWaitFor([&] { return gallery.has_value(); }, 60000));
        // The learnt styles beside the k-means split: the model and the variants the learner
        // chose (as many as the panel's grid shows), each described.
        if (gallery) {
            const std::size_t variants = session->runs()[0].state.styleVariants.size();
            EXPECT_EQ(gallery->styleImages.size(),
                      variants == 0 ? 0 : 1 + std::min(variants, kStudioStylesShown - 1));
            EXPECT_EQ(gallery->styles.size(), gallery->styleImages.size());
        }
        return gallery;
    };
    QStringList notes;
    StrokeReadout live;
    const std::optional<GallerySample> gallery = learnOnce(notes, live);
    EXPECT_TRUE(notes.join('\n').contains("training")) << notes.join('\n').toStdString();
    EXPECT_TRUE(std::filesystem::exists(
        strokeTypeClassifierPath(std::filesystem::path(cache.path().toStdString()))));
    EXPECT_EQ(live.count, settings.samples);  // the best model's l samples, read live
    EXPECT_GE(live.recognised, 0);
    EXPECT_LE(live.recognised, live.count);
    EXPECT_GT(live.realDiversity, 0.0);
    ASSERT_TRUE(gallery.has_value());
    EXPECT_EQ(gallery->readout.count, 25);
    EXPECT_GT(gallery->readout.realDiversity, 0.0);
    EXPECT_GE(gallery->readout.diversity, 0.0);

    QStringList again;
    StrokeReadout liveAgain;
    learnOnce(again, liveAgain);
    EXPECT_FALSE(again.join('\n').contains("training")) << again.join('\n').toStdString();
    EXPECT_EQ(liveAgain.count, settings.samples);
}

// File ▸ Open run folder…: what `--batch learn --stop-after 3` leaves — a class's
// checkpoint in RUN/<class>/ — comes into the session with its whole history, keeps the
// session's evaluators (a learn folder has none of its own), and continues to the end.
TEST(StudioSessionTest, ARunFolderOpensWithItsRunAndContinuesIt) {
    const auto session = sessionWithEvaluator();
    QTemporaryDir run;
    ASSERT_TRUE(run.isValid());
    const LearnSettings settings = smallRun(6);
    {
        StrokeEvaluator evaluator = test::tinyEvaluator();
        const auto writer = makeStrokeWriter(settings.writer);
        StrokeLearner learner(settings, *writer, evaluator);
        learner.start();
        for (int g = 0; g < 3; ++g) {
            learner.step();
        }
        const std::filesystem::path folder =
            learningClassFolder(run.path().toStdString(), StrokeClass::Heng);
        std::filesystem::create_directories(folder);
        writeLearningCheckpoint(folder, learner.state());
    }
    QSignalSpy opened(session.get(), &StudioSession::projectOpened);
    QSignalSpy failed(session.get(), &StudioSession::workFailed);
    session->openRunFolder(run.path());
    ASSERT_TRUE(opened.wait(20000));
    EXPECT_TRUE(failed.isEmpty());
    ASSERT_EQ(session->runs().size(), 1u);
    const LearnState& state = session->runs()[0].state;
    EXPECT_EQ(state.settings, settings);
    EXPECT_EQ(state.population.generation, 3);
    EXPECT_EQ(state.history.size(), 3u);
    EXPECT_TRUE(session->hasEvaluator(StrokeClass::Heng));

    QSignalSpy ended(session.get(), &StudioSession::learningEnded);
    session->continueLearning(0);
    ASSERT_TRUE(ended.wait(30000));
    EXPECT_TRUE(ended.front().at(1).toBool());  // finished
    EXPECT_EQ(session->runs()[0].state.history.size(), 6u);

    // A folder that is neither: a clear refusal, the session as it was.
    QTemporaryDir empty;
    session->openRunFolder(empty.path());
    ASSERT_TRUE(failed.wait(20000));
    EXPECT_EQ(session->runs().size(), 1u);
}

// The studio's gallery is the one `--batch learn` and `run` write (StrokeLearner::gallery, the
// engine's writeModelGallery): the same model and seed give the same images with the simulated
// writer too, whose strokes depend on the seed each is written with (the studio once
// wrote sample k with seed + k, and its galleries differed from RUN/<class>/gallery).
TEST(StudioSessionTest, TheGalleryIsTheBatchGalleryWithTheSimulatedWriterToo) {
    const auto session = sessionWithEvaluator();
    QSignalSpy ended(session.get(), &StudioSession::learningEnded);
    LearnSettings settings = smallRun(1);
    settings.writer = WriterKind::Simulated;
    settings.populationSize = 4;
    settings.samples = 1;
    const int run = session->startLearning(settings);
    ASSERT_TRUE(ended.wait(120000));
    const LearnState state = session->runs()[0].state;
    ASSERT_TRUE(state.finished());

    std::optional<GallerySample> gallery;
    QObject::connect(session.get(), &StudioSession::galleryReady,
                     [&](const GallerySample& sample) { gallery = sample; });
    constexpr int kCount = 4;
    session->sampleGallery(run, state.settings.seed, kCount);
    ASSERT_TRUE(QTest::qWaitFor([&] { return gallery.has_value(); }, 60000));

    const auto writer = makeStrokeWriter(WriterKind::Simulated);
    StrokeEvaluator evaluator = test::tinyEvaluator();
    StrokeLearner learner(state.settings, *writer, evaluator);
    learner.resume(state);
    std::vector<double> scores;
    const std::vector<GrayImage> expected = learner.gallery(kCount, &scores);
    ASSERT_EQ(gallery->images.size(), expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i) {
        EXPECT_EQ(gallery->images[i].pixels, expected[i].pixels) << "sample " << i;
        EXPECT_DOUBLE_EQ(gallery->scores[i], scores[i]) << "sample " << i;
    }
}

TEST(StudioSessionTest, AProjectSavesAndReopensWithItsEvaluatorsRunsAndSettings) {
    QTemporaryDir folder;
    LearnState saved;
    {
        const auto session = sessionWithEvaluator();
        QSignalSpy ended(session.get(), &StudioSession::learningEnded);
        session->startLearning(smallRun(5));
        ASSERT_TRUE(ended.wait(30000));
        saved = session->runs()[0].state;
        QSignalSpy written(session.get(), &StudioSession::projectSaved);
        session->saveProject(folder.path());
        ASSERT_TRUE(written.wait(20000));
    }
    test::uiTestApplication();
    StudioSession reopened(defaultDataset());
    QSignalSpy opened(&reopened, &StudioSession::projectOpened);
    reopened.openProject(folder.path());
    ASSERT_TRUE(opened.wait(20000));
    EXPECT_EQ(reopened.projectFolder(), folder.path());
    ASSERT_TRUE(reopened.hasEvaluator(StrokeClass::Heng));
    EXPECT_EQ(reopened.evaluatorTraining(StrokeClass::Heng)->epochsRun, 1);
    ASSERT_EQ(reopened.runs().size(), 1u);
    const LearnState& state = reopened.runs()[0].state;
    EXPECT_EQ(state.population.generation, saved.population.generation);
    EXPECT_EQ(state.population.bestEver, saved.population.bestEver);
    EXPECT_EQ(state.history.size(), saved.history.size());
    EXPECT_EQ(state.stages.size(), saved.stages.size());
    EXPECT_EQ(reopened.learnSettings().generations, 5);
    EXPECT_EQ(reopened.learnSettings().seed, 7u);
}

TEST(StudioSessionTest, AWorkerErrorReachesTheUserWithTheReason) {
    test::uiTestApplication();
    StudioSession session(defaultDataset());
    QSignalSpy failed(&session, &StudioSession::workFailed);
    QTemporaryDir empty;
    session.openProject(empty.path());
    ASSERT_TRUE(failed.wait(10000));
    EXPECT_TRUE(failed.front().at(1).toString().contains(QStringLiteral("project.json")))
        << failed.front().at(1).toString().toStdString();
    failed.clear();
    session.startLearning(smallRun(5));  // no evaluator for heng
    ASSERT_EQ(failed.size(), 1);
    EXPECT_TRUE(failed.front().at(1).toString().contains(QStringLiteral("heng")));
}

}  // namespace
}  // namespace calligraphy::ui
