// SPDX-License-Identifier: Apache-2.0
// The studio's work panels with real data, driven as a user drives them: training an evaluator
// from the Evaluator panel (loss curve, reconstructions, the Fig. 6 box plot, a dropped
// picture scored), a small learning run from the Evolution panel (the chart receives every
// generation, the stages fill in, pause and stop answer), the gallery of the result, and a run
// stopped by closing the window that continues after the project is reopened.

#include <gtest/gtest.h>

#include <QAction>
#include <QCheckBox>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QSlider>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QtCharts/QBoxPlotSeries>
#include <QtCharts/QChartView>
#include <QtCharts/QLineSeries>
#include <cstdio>
#include <memory>

#include "arm/arm_panel.h"
#include "arm/arm_view.h"
#include "character_writing/characters_panel.h"
#include "core/atomic_file.h"
#include "evaluator/evaluator_panel.h"
#include "evolution/evolution_panel.h"
#include "evolution/fitness_chart.h"
#include "export/trajectory_export.h"
#include "gallery/envelope_view.h"
#include "gallery/gallery_panel.h"
#include "io/image_file.h"
#include "main_window.h"
#include "session/studio_session.h"
#include "session/writing_playback.h"
#include "strokes/dataset_file.h"
#include "strokes/training_sets.h"
#include "teaching/practice_grid_view.h"
#include "teaching/teaching_window.h"
#include "tiny_evaluator.h"
#include "ui_test_application.h"
#include "widgets/image_grid.h"

namespace calligraphy::ui {
namespace {

constexpr int kWait = 30000;

std::unique_ptr<MainWindow> openWindow() {
    test::uiTestApplication();
    auto window = std::make_unique<MainWindow>(defaultDataset());
    window->show();
    EXPECT_TRUE(QTest::qWaitForWindowExposed(window.get()));
    return window;
}

LearnSettings smallRun(int generations) {
    LearnSettings settings;
    settings.fitness = FitnessKind::Paper;  // no stroke-type classifier to train: quick
    settings.stroke = StrokeClass::Heng;
    settings.generations = generations;
    settings.populationSize = 8;
    settings.samples = 2;
    settings.seed = 3;
    return settings;
}

TEST(StudioPanelsTest, EvaluatorPanelTrainsShowsReconstructionsVerifiesAndScoresADrop) {
    const auto window = openWindow();
    EvaluatorPanel& panel = *window->evaluatorPanel();
    panel.checkClasses({StrokeClass::Na});
    panel.setEpochs(2);
    panel.setImagesPerClass(20);
    panel.trainAction()->trigger();
    ASSERT_TRUE(
        QTest::qWaitFor([&] { return window->session().hasEvaluator(StrokeClass::Na); }, kWait));
    EXPECT_EQ(panel.trainLoss()->count(), 2);
    EXPECT_EQ(panel.validationLoss()->count(), 2);
    EXPECT_GT(panel.trainLoss()->at(0).y(), 0.0);

    // Six real test strokes of 捺, each beside its reconstruction, difference and score.
    ASSERT_TRUE(QTest::qWaitFor([&] { return panel.inspection()->filledCells() == 18; }, kWait));
    EXPECT_TRUE(panel.inspection()->caption(2).startsWith(QStringLiteral("score 0.")))
        << panel.inspection()->caption(2).toStdString();

    panel.verifyAction()->trigger();
    ASSERT_TRUE(QTest::qWaitFor([&] { return panel.verifiedClasses() == 1; }, kWait));
    const auto boxes = panel.boxPlot()->chart()->series();
    ASSERT_EQ(boxes.size(), 3);  // poor, acceptable, good
    for (QtCharts::QAbstractSeries* series : boxes) {
        EXPECT_EQ(static_cast<QtCharts::QBoxPlotSeries*>(series)->count(), 1);
    }

    // A picture of a real test stroke, saved as a user's file would be, dropped on the panel.
    QTemporaryDir folder;
    const std::vector<SampleSpec> test = selectClassSamples(defaultDataset(), StrokeClass::Na).test;
    NormalizationSpec large;
    large.frameSize = 96;
    large.longerSide = 80;
    const QString path = folder.filePath(QStringLiteral("my-stroke.png"));
    writePngFile(renderSample(defaultDataset(), test.front(), large), path.toStdString());
    panel.scoreFile(path);
    ASSERT_TRUE(QTest::qWaitFor([&] { return panel.droppedScore()->filledCells() == 3; }, kWait));
    EXPECT_TRUE(window->lastErrorText().isEmpty()) << window->lastErrorText().toStdString();
}

TEST(StudioPanelsTest, EvolutionPanelChartsEveryGenerationAndAnswersPauseAndStop) {
    const auto window = openWindow();
    StrokeEvaluator evaluator = test::tinyEvaluator();
    window->session().addEvaluator(evaluator);
    EvolutionPanel& panel = *window->evolutionPanel();
    // The paper's values are the defaults.
    const LearnSettings defaults = panel.settings();
    EXPECT_EQ(defaults.points, 6);
    EXPECT_EQ(defaults.populationSize, 60);
    EXPECT_EQ(defaults.generations, 2000);
    EXPECT_DOUBLE_EQ(defaults.F, 0.9);
    EXPECT_DOUBLE_EQ(defaults.Cr, 0.6);
    EXPECT_EQ(defaults.fitness, FitnessKind::Class);  // the project's default, as `--batch learn`
    EXPECT_EQ(defaults.islands, 1);
    LearnSettings islands = smallRun(100000);
    islands.islands = 3;
    islands.migrationInterval = 15;  // not on the panel, kept from what it was given
    panel.setSettings(islands);
    EXPECT_EQ(panel.settings().islands, 3);
    EXPECT_EQ(panel.settings().migrationInterval, 15);

    panel.setSettings(smallRun(100000));
    EXPECT_EQ(panel.settings().fitness, FitnessKind::Paper);
    panel.startAction()->trigger();
    ASSERT_TRUE(QTest::qWaitFor([&] { return panel.chart()->pointCount() >= 10; }, kWait));
    EXPECT_EQ(panel.individuals()->filledCells(), 3);  // best, median, worst written
    EXPECT_EQ(panel.currentBest()->filledCells(), 1);
    EXPECT_GE(panel.stages()->filledCells(), 0);

    panel.pauseAction()->trigger();
    EXPECT_EQ(panel.pauseAction()->text(), QStringLiteral("&Resume"));
    QTest::qWait(300);
    const int paused = panel.chart()->pointCount();
    QTest::qWait(400);
    EXPECT_EQ(panel.chart()->pointCount(), paused);
    panel.pauseAction()->trigger();
    ASSERT_TRUE(QTest::qWaitFor([&] { return panel.chart()->pointCount() > paused + 3; }, kWait));

    panel.stopAction()->trigger();
    ASSERT_TRUE(QTest::qWaitFor([&] { return !window->session().isLearning(); }, 1000))
        << "stop must answer within a second";
    const LearnState& state = window->session().runs().front().state;
    // Every generation reached the chart, in order, with the band around the mean.
    ASSERT_EQ(panel.chart()->pointCount(), state.population.generation);
    for (int g = 0; g < panel.chart()->pointCount(); ++g) {
        const QPointF mean = panel.chart()->meanSeries()->at(g);
        EXPECT_EQ(mean.x(), g + 1);
        EXPECT_DOUBLE_EQ(mean.y(), state.history[static_cast<std::size_t>(g)].mean);
    }
    EXPECT_TRUE(panel.continueAction()->isEnabled());
    EXPECT_FALSE(panel.stopAction()->isEnabled());
}

TEST(StudioPanelsTest, GalleryShowsTwentyFiveSamplesVariantsAndTheEnvelope) {
    const auto window = openWindow();
    StrokeEvaluator evaluator = test::tinyEvaluator();
    window->session().addEvaluator(evaluator);
    window->evolutionPanel()->setSettings(smallRun(4));
    window->evolutionPanel()->startAction()->trigger();
    GalleryPanel& gallery = *window->galleryPanel();
    ASSERT_TRUE(QTest::qWaitFor([&] { return gallery.gallery()->filledCells() == 25; }, kWait));
    EXPECT_TRUE(gallery.envelope()->hasModel());
    EXPECT_EQ(gallery.variants()->filledCells(), 2);
    EXPECT_TRUE(window->evolutionPanel()->stages()->filledCells() == kLearningStages);

    // A class-fitness run that found style variants: the panel shows the learnt styles, a
    // sample of each with its length, width and slant, instead of the k-means split.
    {
        GallerySample learnt;
        learnt.run = 0;
        learnt.seed = window->session().runs().front().state.settings.seed;
        learnt.images.assign(25, GrayImage(28, 28, 0.0f));
        learnt.scores.assign(25, 0.5);
        learnt.variant.assign(25, 0);
        learnt.variants = 1;
        learnt.model = bestModel(window->session().runs().front().state);
        learnt.styleImages.assign(3, GrayImage(28, 28, 1.0f));
        learnt.styles = {{26, 2.3, 0.14}, {33, 2.5, 0.05}, {20, 2.1, 0.21}};
        learnt.readout = {24, 25, 0.031, 0.043, 0.836, 0.805, 0};
        emit window->session().galleryReady(learnt);
        EXPECT_EQ(gallery.variants()->filledCells(), 3);
        EXPECT_EQ(gallery.variants()->caption(1), "2 · 33 mm · 2.5 mm · 3°");
        // Its brushwork beside the round pen's, as the report gives it.
        EXPECT_TRUE(gallery.summaryText().endsWith(
            " · recognised 24/25 · diversity 0.031 (real 0.043) · shape 0.84 (round pen 0.81) "
            "· blobs 0"))
            << gallery.summaryText().toStdString();
    }

    // A second run, compared side by side.
    window->evolutionPanel()->setSettings(smallRun(3));
    window->evolutionPanel()->startAction()->trigger();
    ASSERT_TRUE(QTest::qWaitFor(
        [&] { return window->session().runs().size() == 2 && !window->session().isLearning(); },
        kWait));
    gallery.setCompareRun(0);
    ASSERT_TRUE(
        QTest::qWaitFor([&] { return gallery.compareGallery()->filledCells() == 25; }, kWait));

    const QImage before = gallery.gallery()->image(0);
    gallery.resampleAction()->trigger();
    ASSERT_TRUE(QTest::qWaitFor([&] { return gallery.gallery()->image(0) != before; }, kWait));
}

TEST(StudioPanelsTest, ARunStoppedByClosingTheWindowContinuesAfterReopening) {
    QTemporaryDir project;
    int stoppedAt = 0;
    {
        const auto window = openWindow();
        StrokeEvaluator evaluator = test::tinyEvaluator();
        window->session().addEvaluator(evaluator);
        window->saveProject(project.path());
        window->evolutionPanel()->setSettings(smallRun(100000));
        window->evolutionPanel()->startAction()->trigger();
        ASSERT_TRUE(QTest::qWaitFor(
            [&] { return window->evolutionPanel()->chart()->pointCount() >= 5; }, kWait));
        window->close();  // stops the run and saves the project
        stoppedAt = window->session().runs().front().state.population.generation;
        EXPECT_FALSE(window->session().isLearning());
    }
    const auto window = openWindow();
    window->openProject(project.path());
    ASSERT_TRUE(QTest::qWaitFor([&] { return window->session().runs().size() == 1; }, kWait));
    EXPECT_EQ(window->session().runs().front().state.population.generation, stoppedAt);
    EXPECT_EQ(window->evolutionPanel()->chart()->pointCount(), stoppedAt);
    ASSERT_TRUE(window->evolutionPanel()->continueAction()->isEnabled());
    window->evolutionPanel()->continueAction()->trigger();
    ASSERT_TRUE(QTest::qWaitFor(
        [&] { return window->evolutionPanel()->chart()->pointCount() > stoppedAt + 2; }, kWait));
    window->evolutionPanel()->stopAction()->trigger();
    ASSERT_TRUE(QTest::qWaitFor([&] { return !window->session().isLearning(); }, kWait));
}

TEST(StudioPanelsTest, GalleryExportsTheSheetTrajectoriesJointAnglesAndPrograms) {
    const auto window = openWindow();
    StrokeEvaluator evaluator = test::tinyEvaluator();
    window->session().addEvaluator(evaluator);
    window->evolutionPanel()->setSettings(smallRun(3));
    window->evolutionPanel()->startAction()->trigger();
    GalleryPanel& gallery = *window->galleryPanel();
    ASSERT_TRUE(QTest::qWaitFor([&] { return gallery.hasSample(); }, kWait));
    QTemporaryDir folder;
    int exported = 0;
    QObject::connect(&window->session(), &StudioSession::exported, [&] { ++exported; });
    const QString csv = folder.filePath(QStringLiteral("samples.csv"));
    const QString sheet = folder.filePath(QStringLiteral("sheet.png"));
    const QString joints = folder.filePath(QStringLiteral("joints.csv"));
    gallery.exportTo(GalleryExportKind::TrajectoriesCsv, csv);
    gallery.exportTo(GalleryExportKind::Sheet, sheet);
    gallery.exportTo(GalleryExportKind::JointAngles, joints);
    const QString program = folder.filePath(QStringLiteral("stroke.gcode"));
    gallery.exportTo(GalleryExportKind::GrblProgram, program);
    const QString uarm = folder.filePath(QStringLiteral("stroke-uarm.gcode"));
    gallery.exportTo(GalleryExportKind::UArmProgram, uarm);
    const QString dobot = folder.filePath(QStringLiteral("stroke-dobot.csv"));
    gallery.exportTo(GalleryExportKind::DobotProgram, dobot);
    ASSERT_TRUE(QTest::qWaitFor([&] { return exported == 6; }, kWait))
        << window->lastErrorText().toStdString();
    const std::vector<std::uint8_t> bytes = readFileBytes(csv.toStdString());
    const TrajectoryExport back =
        parseTrajectoryExportCsv(std::string(bytes.begin(), bytes.end()), "samples.csv");
    EXPECT_EQ(back.points.size(), 25u * 6u);  // the 25 shown samples, T = 6 points each
    EXPECT_GT(QFile(sheet).size(), 1000);
    EXPECT_GT(QFile(joints).size(), 1000);
    QFile gcode(program);
    ASSERT_TRUE(gcode.open(QIODevice::ReadOnly));
    EXPECT_TRUE(gcode.readAll().contains("G1 "));
    QFile uarmFile(uarm), dobotFile(dobot);
    ASSERT_TRUE(uarmFile.open(QIODevice::ReadOnly));
    ASSERT_TRUE(dobotFile.open(QIODevice::ReadOnly));
    EXPECT_TRUE(uarmFile.readAll().contains("uArm Swift Pro"));
    EXPECT_TRUE(dobotFile.readAll().startsWith("# Dobot Magician"));
}

TEST(StudioPanelsTest, ArmPanelPlaysScrubsAndShowsInkAndTheCamerasView) {
    const auto window = openWindow();
    StrokeEvaluator evaluator = test::tinyEvaluator();
    window->session().addEvaluator(evaluator);
    window->evolutionPanel()->setSettings(smallRun(3));
    window->evolutionPanel()->startAction()->trigger();
    ArmPanel& arm = *window->armPanel();
    ASSERT_TRUE(QTest::qWaitFor([&] { return arm.steps() > 100; }, kWait));
    EXPECT_EQ(arm.scrubber()->maximum(), arm.steps() - 1);
    EXPECT_FALSE(arm.cameraView()->pixmap(Qt::ReturnByValue).isNull());

    arm.playAction()->trigger();
    ASSERT_TRUE(QTest::qWaitFor([&] { return arm.currentStep() > 50; }, 5000));
    arm.playAction()->trigger();  // pause
    const int paused = arm.currentStep();
    QTest::qWait(200);
    EXPECT_EQ(arm.currentStep(), paused);
    arm.scrubber()->setValue(arm.steps() - 1);
    EXPECT_EQ(arm.currentStep(), arm.steps() - 1);

    // The ink appears as the brush moves: none before it touches the paper, the stroke at the end.
    const LearnState& state = window->session().runs().front().state;
    WritingPlayback playback;
    playback.setTrajectory(
        {decodeTrajectoryModel(state.population.bestEver).mean, state.settings.order});
    const auto inkSum = [](const GrayImage& ink) {
        double sum = 0;
        for (const float value : ink.pixels) {
            sum += value;
        }
        return sum;
    };
    EXPECT_EQ(inkSum(playback.scene(0).ink), 0.0);
    const double atEnd = inkSum(playback.scene(playback.steps() - 1).ink);
    EXPECT_GT(atEnd, 10.0);
    const std::size_t quarter =
        playback.writeBegin() + (playback.writeEnd() - playback.writeBegin()) / 4;
    const double atQuarter = inkSum(playback.scene(quarter).ink);
    EXPECT_GT(atQuarter, 0.0);
    EXPECT_LT(atQuarter, atEnd);
    std::printf("ink at a quarter of the stroke %.0f, half %.0f, end %.0f\n", atQuarter,
                inkSum(playback.scene((playback.writeBegin() + playback.writeEnd()) / 2).ink),
                atEnd);
    const GrayImage photo = playback.cameraPhoto(playback.steps() - 1);
    EXPECT_EQ(photo.width, 512);
    EXPECT_EQ(photo.height, 384);
}

TEST(StudioPanelsTest, CharactersPanelWritesTextBesideTheGlyphAndTheArmWritesIt) {
    const auto window = openWindow();
    StrokeEvaluator evaluator = test::tinyEvaluator();
    window->session().addEvaluator(evaluator);
    window->evolutionPanel()->setSettings(smallRun(3));
    window->evolutionPanel()->startAction()->trigger();
    ASSERT_TRUE(QTest::qWaitFor(
        [&] { return !window->session().runs().empty() && !window->session().isLearning(); },
        kWait));

    // 十 and 二 need no class but 横 (its 竖 is written by 横's model, rotated).
    CharactersPanel& panel = *window->charactersPanel();
    panel.textEdit()->setText(QStringLiteral("十 二"));
    panel.writeButton()->click();
    ASSERT_TRUE(QTest::qWaitFor([&] { return panel.written().has_value(); }, kWait))
        << panel.statusLabel()->text().toStdString();
    ASSERT_EQ(panel.characterList()->count(), 2);
    EXPECT_TRUE(panel.characterList()->item(0)->text().startsWith(QStringLiteral("十  IoU 0.")));
    ASSERT_EQ(panel.strokeTable()->rowCount(), 2);  // 十: 横, then 竖
    EXPECT_TRUE(panel.strokeTable()->item(0, 1)->text().startsWith(QStringLiteral("横")));
    EXPECT_TRUE(panel.strokeTable()->item(1, 1)->text().startsWith(QStringLiteral("竖")));
    EXPECT_TRUE(panel.strokeTable()->item(1, 2)->text().startsWith(QStringLiteral("横")));
    EXPECT_FALSE(panel.imageLabel()->pixmap(Qt::ReturnByValue).isNull());
    EXPECT_TRUE(panel.figuresLabel()->text().contains(QStringLiteral("IoU 0.")));
    const double placed = panel.written()->characters[0].measure.written.iou;

    // Refined: each stroke bent towards the glyph where it stays its stroke (the quiz check),
    // the character no further from the glyph than placed; every stroke still accepted.
    panel.refineBox()->setChecked(true);
    panel.writeButton()->click();
    ASSERT_TRUE(
        QTest::qWaitFor([&] { return panel.written() && panel.written()->request.refine; }, kWait));
    EXPECT_GE(panel.written()->characters[0].measure.written.iou, placed - 1e-9);
    for (const StrokeMeasure& stroke : panel.written()->characters[0].measure.strokes) {
        EXPECT_TRUE(stroke.quizAccepted) << stroke.quizProblem;
    }

    // Watch: the 3D arm panel plays the whole character, pen-up travel included.
    panel.characterList()->setCurrentRow(0);
    panel.watchButton()->click();
    ArmPanel& arm = *window->armPanel();
    EXPECT_EQ(static_cast<std::size_t>(arm.steps()),
              panel.written()->characters[0].written.motion.motion.steps());
    EXPECT_TRUE(arm.playAction()->isChecked());
    arm.playAction()->setChecked(false);

    // Teaching mode, stroke by stroke: each stroke named with its number, lit in the character.
    TeachingWindow& teaching = *window->openCharacterTeaching(0, false);
    EXPECT_EQ(teaching.steps(), arm.steps());
    EXPECT_EQ(teaching.currentStroke(), 0);
    EXPECT_EQ(teaching.hanzi()->text(), QStringLiteral("横"));
    EXPECT_TRUE(teaching.english()->text().startsWith(QStringLiteral("stroke 1 of 2")))
        << teaching.english()->text().toStdString();
    teaching.stepAction()->trigger();  // to the end of the 横
    EXPECT_EQ(teaching.currentStroke(), 0);
    teaching.stepAction()->trigger();  // through the travel and the 竖
    EXPECT_EQ(teaching.currentStroke(), 1);
    EXPECT_EQ(teaching.hanzi()->text(), QStringLiteral("竖"));
    EXPECT_TRUE(teaching.english()->text().contains(QStringLiteral("stroke 2 of 2 · vertical")));
    EXPECT_FALSE(teaching.variants()->isVisible());
    teaching.close();

    // Bad text: a clear message naming the character, never a crash; the last result stays.
    panel.textEdit()->setText(QStringLiteral("十a"));
    panel.writeButton()->click();
    ASSERT_TRUE(QTest::qWaitFor([&] { return panel.writeButton()->isEnabled(); }, kWait));
    EXPECT_TRUE(panel.statusLabel()->text().contains(QStringLiteral("U+0061")))
        << panel.statusLabel()->text().toStdString();
    // 永 needs classes this session has not learnt: the message says which and what to do.
    panel.textEdit()->setText(QStringLiteral("永"));
    panel.writeButton()->click();
    ASSERT_TRUE(QTest::qWaitFor([&] { return panel.writeButton()->isEnabled(); }, kWait));
    EXPECT_TRUE(panel.statusLabel()->text().contains(QStringLiteral("learn")))
        << panel.statusLabel()->text().toStdString();
    EXPECT_EQ(panel.characterList()->count(), 2);
}

TEST(StudioPanelsTest, TeachingModeWritesTheStrokeSlowlyThenShowsLearnedVariants) {
    const auto window = openWindow();
    StrokeEvaluator evaluator = test::tinyEvaluator();
    window->session().addEvaluator(evaluator);
    window->evolutionPanel()->setSettings(smallRun(3));
    window->evolutionPanel()->startAction()->trigger();
    ASSERT_TRUE(QTest::qWaitFor([&] { return window->armPanel()->steps() > 0; }, kWait));
    TeachingWindow& teaching = *window->openTeachingMode(false);
    EXPECT_EQ(teaching.hanzi()->text(), QStringLiteral("横"));  // from the engine's class table
    ASSERT_GT(teaching.steps(), 100);
    EXPECT_EQ(teaching.currentStep(), 0);
    teaching.stepAction()->trigger();
    EXPECT_GT(teaching.currentStep(), 0);
    teaching.playAction()->trigger();
    QTest::qWait(300);
    EXPECT_GT(teaching.currentStep(), teaching.steps() / 20);
    // Single steps to the end: the stroke is complete, and then ten learned variants appear.
    for (int i = 0; i < 30 && teaching.currentStep() < teaching.steps() - 1; ++i) {
        teaching.stepAction()->trigger();
    }
    EXPECT_EQ(teaching.currentStep(), teaching.steps() - 1);
    EXPECT_TRUE(teaching.sheet()->hasInk());
    ASSERT_TRUE(QTest::qWaitFor([&] { return teaching.variants()->filledCells() == 10; }, kWait));
    teaching.close();
}

TEST(StudioPanelsTest, AboutBoxCarriesTheDataLicences) {
    const auto window = openWindow();
    QAction* about = nullptr;
    for (QAction* menu : window->menuBar()->actions()) {
        for (QAction* action : menu->menu()->actions()) {
            if (action->text() == QStringLiteral("&About Calligraphy Studio")) {
                about = action;
            }
        }
    }
    ASSERT_NE(about, nullptr);
    about->trigger();
    auto* box = window->findChild<QMessageBox*>();
    ASSERT_NE(box, nullptr);
    // The program's own licence, then the data's.
    EXPECT_TRUE(box->text().contains(QStringLiteral("Apache License 2.0")));
    EXPECT_TRUE(box->detailedText().contains(QStringLiteral("Apache License")));
    EXPECT_TRUE(box->detailedText().contains(QStringLiteral("ARPHIC PUBLIC LICENSE")));
    EXPECT_TRUE(box->detailedText().contains(QStringLiteral("MIT License")));
    box->close();
}

}  // namespace
}  // namespace calligraphy::ui
