// SPDX-License-Identifier: Apache-2.0
// calligraphy-screenshot-tour OUTDIR [--lang zh_CN] [--character-models RUN]
// [--practice-models MODELS]: opens the studio,
// fills every panel with real data — an evaluator of 横 trained for a few epochs on 100 images, its
// reconstructions, its Fig. 6 verification, a dropped picture scored, a learning run of 40
// generations (Np = 20, l = 4), its gallery and the arm writing it, whole characters — and saves
// the whole window with each panel in front as OUTDIR/<panel>.png (QWidget::grab). Not a test:
// tools/screenshots.sh runs it under Xvfb so a person can look at what a user sees.

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QDir>
#include <QDockWidget>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTabletEvent>
#include <QTest>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "arm/arm_panel.h"
#include "arm/arm_view.h"
#include "character_writing/characters_panel.h"
#include "evaluation/model_file.h"
#include "evaluator/evaluator_panel.h"
#include "evolution/evolution_panel.h"
#include "evolution/fitness_chart.h"
#include "gallery/gallery_panel.h"
#include "grading/path_measures.h"
#include "io/image_file.h"
#include "language.h"
#include "main_window.h"
#include "nn/gemm.h"
#include "practice/practice_board.h"
#include "practice/practice_canvas.h"
#include "practice/practice_panel.h"
#include "session/studio_session.h"
#include "strokes/dataset_file.h"
#include "strokes/training_sets.h"
#include "teaching/teaching_window.h"
#include "widgets/image_grid.h"

using namespace calligraphy;
using namespace calligraphy::ui;

namespace {

bool waitFor(const std::function<bool()>& done, int ms) {
    return QTest::qWaitFor(done, ms);
}

void shoot(MainWindow& window, const QString& dock, const QString& file) {
    if (auto* panel = window.findChild<QDockWidget*>(dock)) {
        panel->show();
        panel->raise();
    }
    QTest::qWait(400);
    window.grab().save(file);
    std::printf("wrote %s\n", qPrintable(file));
}

QString argumentAfter(const QString& option) {
    const QStringList arguments = QApplication::arguments();
    const int at = arguments.indexOf(option);
    return at > 0 && at + 1 < arguments.size() ? arguments.at(at + 1) : QString();
}

// Stroke `index` of a character as a hand writes it with a pen tablet: along its median, a
// little off and wavering, pressing into the middle of it (`reversed`: from the wrong end).
void writeByHand(PracticeCanvas& canvas, const CharacterRecord& character, int index,
                 bool reversed) {
    grading::Path points = grading::resampleEvenly(
        grading::toPath(character.strokes.at(static_cast<std::size_t>(index)).median), 40);
    if (reversed) {
        std::reverse(points.begin(), points.end());
    }
    for (std::size_t i = 0; i < points.size(); ++i) {
        const double t = static_cast<double>(i) / static_cast<double>(points.size() - 1);
        const double pressure = 0.35 + 0.3 * std::sin(t * 3.14159) - 0.1 * t;
        const QPointF local =
            canvas.toWidget(points[i].x + 8, points[i].y - 10 + 6 * std::sin(t * 6));
        const QEvent::Type type = i == 0 ? QEvent::TabletPress : QEvent::TabletMove;
        QTabletEvent event(
            type, local, QPointF(canvas.mapToGlobal(local.toPoint())), QTabletEvent::Stylus,
            QTabletEvent::Pen, pressure, 0, 0, 0, 0, 0, Qt::NoModifier, 1,
            type == QEvent::TabletPress ? Qt::LeftButton : Qt::NoButton, Qt::LeftButton);
        QCoreApplication::sendEvent(&canvas, &event);
        QTest::qWait(4);
    }
    QTabletEvent release(QEvent::TabletRelease, canvas.toWidget(points.back().x, points.back().y),
                         QPointF(), QTabletEvent::Stylus, QTabletEvent::Pen, 0.2, 0, 0, 0, 0, 0,
                         Qt::NoModifier, 1, Qt::LeftButton, Qt::NoButton);
    QCoreApplication::sendEvent(&canvas, &release);
}

bool graded(PracticeBoard& board) {
    return waitFor([&] { return !board.isGrading(); }, 120000);
}

// The Practice panel: 二, its first stroke well written, the second twice from the wrong end
// (the robot then writes it), then right: the verdicts and the result card.
void shootPractice(MainWindow& window, const QString& out) {
    PracticePanel& panel = *window.practicePanel();
    window.findChild<QDockWidget*>(QStringLiteral("practiceDock"))->raise();
    panel.studentEdit()->setText(QStringLiteral("Li Ming"));
    window.session().setPracticeStudent(QStringLiteral("Li Ming"));
    panel.board()->setMissesBeforeHint(2);
    panel.practiseCharacter(QStringLiteral("二"));
    PracticeBoard& board = *panel.board();
    const CharacterRecord character = *board.character();
    QTest::qWait(300);
    writeByHand(*board.canvas(), character, 0, false);
    graded(board);
    writeByHand(*board.canvas(), character, 1, true);
    graded(board);
    writeByHand(*board.canvas(), character, 1, true);
    graded(board);
    waitFor([&] { return !board.canvas()->hintPlaying(); }, 10000);
    shoot(window, QStringLiteral("practiceDock"), out + QStringLiteral("/practice.png"));
    writeByHand(*board.canvas(), character, 1, false);
    graded(board);
    shoot(window, QStringLiteral("practiceDock"), out + QStringLiteral("/practice-result.png"));
}

}  // namespace

int main(int argc, char** argv) {
    calligraphy::nn::initialiseBlas();
    QApplication application(argc, argv);
    if (QApplication::arguments().size() < 2) {
        std::fprintf(stderr, "usage: calligraphy-screenshot-tour OUTDIR [--lang zh_CN]\n");
        return 2;
    }
    const QString out = QApplication::arguments().at(1);
    QDir().mkpath(out);
    installTranslations(application, chooseUiLocale(QApplication::arguments()));

    MainWindow window(defaultDataset());
    window.resize(1600, 1000);
    window.show();
    if (!QTest::qWaitForWindowExposed(&window)) {
        std::fprintf(stderr, "the window never appeared\n");
        return 1;
    }
    const QString practiceModels = argumentAfter(QStringLiteral("--practice-models"));
    if (!practiceModels.isEmpty()) {
        window.session().setClassifierFolder(practiceModels.toStdString());
        for (const StrokeClassInfo& info : strokeClassTable()) {
            const std::filesystem::path file =
                evaluatorPath(practiceModels.toStdString(), info.stroke);
            if (std::filesystem::exists(file)) {
                StrokeEvaluator evaluator = loadEvaluatorFor(file, info.stroke);
                window.session().addEvaluator(evaluator);
            }
        }
        shootPractice(window, out);
        window.session().shutDown();
        return 0;
    }
    shoot(window, QStringLiteral("datasetBrowserDock"), out + QStringLiteral("/dataset.png"));
    // A first start: the panels with nothing yet say what to do next.
    shoot(window, QStringLiteral("evaluatorDock"), out + QStringLiteral("/evaluator-empty.png"));
    shoot(window, QStringLiteral("evolutionDock"), out + QStringLiteral("/evolution-empty.png"));
    shoot(window, QStringLiteral("galleryDock"), out + QStringLiteral("/gallery-empty.png"));

    EvaluatorPanel& evaluator = *window.evaluatorPanel();
    window.findChild<QDockWidget*>(QStringLiteral("evaluatorDock"))->raise();
    evaluator.checkClasses({StrokeClass::Heng});
    evaluator.setEpochs(8);
    evaluator.setImagesPerClass(100);
    evaluator.trainAction()->trigger();
    QTest::qWait(1500);
    shoot(window, QStringLiteral("evaluatorDock"), out + QStringLiteral("/evaluator-training.png"));
    if (!waitFor([&] { return window.session().hasEvaluator(StrokeClass::Heng); }, 300000)) {
        std::fprintf(stderr, "training did not finish\n");
        return 1;
    }
    evaluator.verifyAction()->trigger();
    waitFor([&] { return evaluator.verifiedClasses() == 1; }, 120000);
    const std::vector<SampleSpec> test =
        selectClassSamples(defaultDataset(), StrokeClass::Heng).test;
    NormalizationSpec large;
    large.frameSize = 160;
    large.longerSide = 130;
    const QString picture = out + QStringLiteral("/dropped-stroke.png");
    writePngFile(renderSample(defaultDataset(), test.at(3), large), picture.toStdString());
    evaluator.scoreFile(picture);
    waitFor([&] { return evaluator.droppedScore()->filledCells() == 3; }, 60000);
    waitFor([&] { return evaluator.inspection()->filledCells() == 18; }, 60000);
    shoot(window, QStringLiteral("evaluatorDock"), out + QStringLiteral("/evaluator.png"));

    EvolutionPanel& evolution = *window.evolutionPanel();
    LearnSettings settings;  // the class fitness, as a user starts it (trains the classifier)
    window.session().setClassifierFolder((out + QStringLiteral("/classifier")).toStdString());
    settings.stroke = StrokeClass::Heng;
    settings.generations = 40;
    settings.populationSize = 20;
    settings.samples = 4;
    evolution.setSettings(settings);
    window.findChild<QDockWidget*>(QStringLiteral("evolutionDock"))->raise();
    evolution.startAction()->trigger();
    waitFor([&] { return evolution.chart()->pointCount() >= 15; }, 300000);
    shoot(window, QStringLiteral("evolutionDock"), out + QStringLiteral("/evolution-running.png"));
    waitFor([&] { return !window.session().isLearning(); }, 600000);
    shoot(window, QStringLiteral("evolutionDock"), out + QStringLiteral("/evolution.png"));

    GalleryPanel& gallery = *window.galleryPanel();
    waitFor([&] { return gallery.gallery()->filledCells() == 25; }, 60000);
    shoot(window, QStringLiteral("galleryDock"), out + QStringLiteral("/gallery.png"));

    // The gallery's video export, as its Export menu runs it (rendered on a worker through OSMesa).
    bool videoDone = false;
    QObject::connect(&window.session(), &StudioSession::exported, [&] { videoDone = true; });
    gallery.exportTo(GalleryExportKind::WritingVideo, out + QStringLiteral("/writing.mp4"));

    ArmPanel& arm = *window.armPanel();
    waitFor([&] { return arm.steps() > 0; }, 60000);
    // A third of the way through the stroke: the brush on the paper, part of the ink laid down.
    arm.seek(static_cast<int>(arm.playback().writeBegin() +
                              (arm.playback().writeEnd() - arm.playback().writeBegin()) / 3));
    shoot(window, QStringLiteral("armDock"), out + QStringLiteral("/arm.png"));
    std::printf("3D view: %s\n",
                arm.view() ? qPrintable(arm.view()->glStatus()) : "no OpenGL context");
    // Whole characters: a run folder's nine models (--character-models DIR, e.g. out/run of the
    // quick preset) write 永和九年 refined; without one, the tour's own 横 writes 十二三.
    CharactersPanel& characters = *window.charactersPanel();
    const int modelsAt = QApplication::arguments().indexOf(QStringLiteral("--character-models"));
    if (modelsAt > 0 && modelsAt + 1 < QApplication::arguments().size()) {
        characters.setModelsFolder(QApplication::arguments().at(modelsAt + 1));
        characters.textEdit()->setText(QStringLiteral("永和九年"));
        characters.refineBox()->setChecked(true);
    } else {
        characters.textEdit()->setText(QStringLiteral("十二三"));
    }
    window.findChild<QDockWidget*>(QStringLiteral("charactersDock"))->raise();
    characters.writeText();
    if (!waitFor([&] { return characters.written().has_value(); }, 120000)) {
        std::fprintf(stderr, "writing characters did not finish: %s\n",
                     qPrintable(characters.statusLabel()->text()));
    }
    shoot(window, QStringLiteral("charactersDock"), out + QStringLiteral("/characters.png"));
    if (characters.written()) {
        characters.watchButton()->click();
        arm.playAction()->setChecked(false);
        arm.seek(arm.steps() * 2 / 3);
        shoot(window, QStringLiteral("armDock"), out + QStringLiteral("/arm-character.png"));
        // Teaching mode for the character, in the middle of its third stroke.
        TeachingWindow& lesson = *window.openCharacterTeaching(0, false);
        lesson.resize(1600, 1000);
        lesson.stepAction()->trigger();
        lesson.stepAction()->trigger();
        lesson.stepAction()->trigger();
        QTest::qWait(300);
        lesson.grab().save(out + QStringLiteral("/teaching-character.png"));
        std::printf("wrote %s/teaching-character.png\n", qPrintable(out));
    }

    TeachingWindow& teaching = *window.openTeachingMode(false);
    teaching.resize(1600, 1000);
    QTest::qWait(300);
    for (int i = 0; i < 25; ++i) {
        teaching.stepAction()->trigger();  // to the end: the whole stroke, then the variants
    }
    waitFor([&] { return teaching.variants()->filledCells() == 10; }, 60000);
    QTest::qWait(300);
    teaching.grab().save(out + QStringLiteral("/teaching.png"));
    std::printf("wrote %s/teaching.png\n", qPrintable(out));
    // "Your turn": a student writes the stroke in teaching mode and it is graded.
    teaching.yourTurnAction()->trigger();
    PracticeBoard& turn = *teaching.practiceBoard();
    QTest::qWait(300);
    writeByHand(*turn.canvas(), *turn.character(), turn.quiz().currentStroke(), false);
    graded(turn);
    QTest::qWait(300);
    teaching.grab().save(out + QStringLiteral("/teaching-your-turn.png"));
    std::printf("wrote %s/teaching-your-turn.png\n", qPrintable(out));
    shootPractice(window, out);
    if (waitFor([&] { return videoDone; }, 300000)) {
        std::printf("wrote the writing video under %s\n", qPrintable(out));
    } else {
        std::fprintf(stderr, "the video export did not finish: %s\n",
                     qPrintable(window.lastErrorText()));
    }
    window.session().shutDown();
    return 0;
}
