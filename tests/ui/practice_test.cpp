// SPDX-License-Identifier: Apache-2.0
// "Your turn" (ui/practice): a student's stroke written on the practice sheet with synthesized
// mouse, pen-tablet and touch events and graded by the engine's grader at pen up — its verdict,
// the pen's pressure reaching the ink and the grade, a character quiz driven to its result card
// (a stroke out of order, a backwards one, the robot's hint after the misses, a retry), the
// attempts kept in the project and exported as CSV.

#include <gtest/gtest.h>

#include <QDockWidget>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QSlider>
#include <QTabletEvent>
#include <QTest>
#include <QTouchEvent>
#include <QWindow>
#include <cmath>
#include <memory>

#include "grading/path_measures.h"
#include "main_window.h"
#include "practice/practice_board.h"
#include "practice/practice_canvas.h"
#include "practice/practice_history_chart.h"
#include "practice/practice_panel.h"
#include "session/studio_session.h"
#include "strokes/dataset_file.h"
#include "support/test_files.h"
#include "tiny_evaluator.h"
#include "ui_test_application.h"

namespace calligraphy::ui {
namespace {

constexpr int kWait = 60000;

// A session with a tiny 横 evaluator and no stroke-type classifier (an empty cache folder).
std::unique_ptr<StudioSession> practiceSession(const std::string& name) {
    test::uiTestApplication();
    auto session = std::make_unique<StudioSession>(defaultDataset());
    session->setClassifierFolder(calligraphy::testing::freshFolder(name) / "classifier");
    StrokeEvaluator evaluator = test::tinyEvaluator(StrokeClass::Heng);
    session->addEvaluator(evaluator);
    return session;
}

std::uint32_t characterIndex(const char* utf8) {
    return *defaultDataset().findCharacter(utf8);
}

// Stroke `index` of a character's median, every few font units (a hand moves in small steps),
// reversed when asked.
std::vector<grading::PathPoint> medianPoints(const char* character, int index,
                                             bool reversed = false) {
    const CharacterRecord& record = defaultDataset().characters()[characterIndex(character)];
    const grading::Path median =
        grading::toPath(record.strokes.at(static_cast<std::size_t>(index)).median);
    const int count = std::max(8, static_cast<int>(grading::pathLength(median) / 12));
    grading::Path points = grading::resampleEvenly(median, count);
    if (reversed) {
        std::reverse(points.begin(), points.end());
    }
    return points;
}

QPoint onSheet(PracticeCanvas& canvas, const grading::PathPoint& point) {
    return canvas.toWidget(point.x, point.y).toPoint();
}

// The stroke written with the mouse, through the window as a real mouse's events arrive.
void writeWithMouse(PracticeCanvas& canvas, const std::vector<grading::PathPoint>& points) {
    QWindow* window = canvas.window()->windowHandle();
    const auto at = [&](const grading::PathPoint& p) {
        return canvas.mapTo(canvas.window(), onSheet(canvas, p));
    };
    QTest::mousePress(window, Qt::LeftButton, Qt::NoModifier, at(points.front()));
    for (std::size_t i = 1; i < points.size(); ++i) {
        QTest::mouseMove(window, at(points[i]), 2);
    }
    QTest::mouseRelease(window, Qt::LeftButton, Qt::NoModifier, at(points.back()), 2);
}

// The stroke written with a pen tablet: press, moves and release, the pen's pressure going from
// `from` to `to` along it.
void writeWithTablet(PracticeCanvas& canvas, const std::vector<grading::PathPoint>& points,
                     double from, double to) {
    const auto send = [&](QEvent::Type type, const grading::PathPoint& p, double pressure) {
        const QPointF local = canvas.toWidget(p.x, p.y);
        QTabletEvent event(type, local, QPointF(canvas.mapToGlobal(local.toPoint())),
                           QTabletEvent::Stylus, QTabletEvent::Pen, pressure, 10, -5, 0, 0, 0,
                           Qt::NoModifier, 1,
                           type == QEvent::TabletMove ? Qt::NoButton : Qt::LeftButton,
                           type == QEvent::TabletRelease ? Qt::NoButton : Qt::LeftButton);
        QCoreApplication::sendEvent(&canvas, &event);
        QTest::qWait(1);
    };
    const std::size_t last = points.size() - 1;
    for (std::size_t i = 0; i <= last; ++i) {
        const double pressure = from + (to - from) * static_cast<double>(i) / last;
        send(i == 0 ? QEvent::TabletPress : QEvent::TabletMove, points[i], pressure);
    }
    send(QEvent::TabletRelease, points.back(), to);
}

bool waitForGrade(PracticeBoard& board) {
    return QTest::qWaitFor([&] { return !board.isGrading(); }, kWait);
}

double inkSum(const GrayImage& ink) {
    double sum = 0;
    for (int y = 0; y < ink.height; ++y) {
        for (int x = 0; x < ink.width; ++x) {
            sum += ink.at(x, y);
        }
    }
    return sum;
}

std::unique_ptr<PracticeBoard> shownBoard(StudioSession& session) {
    auto board = std::make_unique<PracticeBoard>(session);
    board->resize(1000, 620);
    board->show();
    EXPECT_TRUE(QTest::qWaitForWindowExposed(board.get()));
    return board;
}

TEST(PracticeTest, AStrokeWrittenWithTheMouseIsGradedAtPenUp) {
    const auto session = practiceSession("practice_mouse");
    const auto board = shownBoard(*session);
    board->startStroke(characterIndex("十"), 0);  // 横
    board->canvas()->setMousePressure(0.6);
    writeWithMouse(*board->canvas(), medianPoints("十", 0));
    ASSERT_TRUE(board->isGrading() || !board->headline()->text().isEmpty());
    ASSERT_TRUE(waitForGrade(*board));
    EXPECT_EQ(board->canvas()->lastInput(), PracticeCanvas::Input::Mouse);
    EXPECT_GT(board->canvas()->lastStroke().size(), 8u);
    EXPECT_GT(inkSum(board->canvas()->lastInk()), 0.0);  // the brush's ink, live on the sheet
    // The median itself, written by hand: the right stroke, the right way, scored.
    EXPECT_TRUE(board->headline()->text().contains(QStringLiteral("Accepted")))
        << board->headline()->text().toStdString() << " / " << board->hint()->text().toStdString();
    EXPECT_TRUE(board->reading()->text().contains(QStringLiteral("横")))
        << board->reading()->text().toStdString();
    EXPECT_TRUE(board->reading()->text().contains(QStringLiteral("the right way")));
    EXPECT_TRUE(board->figures()->text().contains(QStringLiteral("score ")))
        << board->figures()->text().toStdString();
    EXPECT_TRUE(board->figures()->text().contains(QStringLiteral("the robot")));
    EXPECT_FALSE(board->hint()->text().isEmpty());
    // Written down, with the mouse's pressure.
    ASSERT_EQ(session->practiceSessions().size(), 1u);
    const PracticeAttempt& attempt = session->practiceSessions().back().attempts.at(0);
    EXPECT_TRUE(attempt.accepted);
    EXPECT_EQ(attempt.character, "十");
    EXPECT_EQ(attempt.type, "heng");
    ASSERT_TRUE(attempt.score.has_value());
    EXPECT_TRUE(attempt.robotScore.has_value());
    ASSERT_FALSE(attempt.points.empty());
    EXPECT_DOUBLE_EQ(attempt.points.front().pressure, 0.6);
    EXPECT_TRUE(board->quiz().finished());
    EXPECT_TRUE(board->resultCard()->isVisible());
}

TEST(PracticeTest, ThePensPressureReachesTheInkAndTheGrade) {
    const auto session = practiceSession("practice_tablet");
    const auto board = shownBoard(*session);
    std::vector<PracticeGrade> grades;
    QObject::connect(board.get(), &PracticeBoard::graded,
                     [&](const PracticeGrade& grade) { grades.push_back(grade); });
    const std::vector<grading::PathPoint> points = medianPoints("十", 0);

    board->startStroke(characterIndex("十"), 0);
    writeWithTablet(*board->canvas(), points, 0.15, 0.9);  // pressing harder as it goes
    ASSERT_TRUE(waitForGrade(*board));
    EXPECT_EQ(board->canvas()->lastInput(), PracticeCanvas::Input::Tablet);
    const grading::PenStroke& varying = board->canvas()->lastStroke();
    EXPECT_LT(varying.front().pressure, 0.2);
    EXPECT_GT(varying.back().pressure, 0.85);

    board->startStroke(characterIndex("十"), 0);
    writeWithTablet(*board->canvas(), points, 0.2, 0.2);
    ASSERT_TRUE(waitForGrade(*board));
    const double light = inkSum(board->canvas()->lastInk());
    board->startStroke(characterIndex("十"), 0);
    writeWithTablet(*board->canvas(), points, 0.9, 0.9);
    ASSERT_TRUE(waitForGrade(*board));
    const double heavy = inkSum(board->canvas()->lastInk());
    EXPECT_GT(heavy, light * 2) << light << " vs " << heavy;

    // The graded brushwork is the same brush's: a heavier pen writes a thicker 横.
    ASSERT_EQ(grades.size(), 3u);
    EXPECT_GT(grades[2].grade.brushwork.inkHeightMm, grades[1].grade.brushwork.inkHeightMm * 1.5);
    const std::vector<PracticeAttempt>& attempts = session->practiceSessions().back().attempts;
    ASSERT_EQ(attempts.size(), 3u);
    EXPECT_LT(attempts[0].points.front().pressure, 0.2);
    EXPECT_GT(attempts[0].points.back().pressure, 0.85);
}

TEST(PracticeTest, ACharacterQuizRunsToItsResultCardWithTheRobotsHint) {
    const auto session = practiceSession("practice_quiz");
    const auto board = shownBoard(*session);
    board->setMissesBeforeHint(2);
    board->startCharacter(characterIndex("十"));
    EXPECT_TRUE(board->prompt()->text().contains(QStringLiteral("Stroke 1 of 2")))
        << board->prompt()->text().toStdString();

    // Miss 1: the 竖 first, out of order.
    writeWithMouse(*board->canvas(), medianPoints("十", 1));
    ASSERT_TRUE(waitForGrade(*board));
    EXPECT_TRUE(board->headline()->text().contains(QStringLiteral("Not yet")));
    EXPECT_TRUE(board->hint()->text().contains(QStringLiteral("later stroke")))
        << board->hint()->text().toStdString();
    EXPECT_EQ(board->quiz().currentStroke(), 0);
    EXPECT_FALSE(board->canvas()->hasHint());

    // Miss 2: the 横 from right to left — and now the robot writes it.
    writeWithMouse(*board->canvas(), medianPoints("十", 0, true));
    ASSERT_TRUE(waitForGrade(*board));
    EXPECT_TRUE(board->reading()->text().contains(QStringLiteral("backwards")))
        << board->reading()->text().toStdString();
    EXPECT_TRUE(board->hint()->text().contains(QStringLiteral("start at the left end")))
        << board->hint()->text().toStdString();
    EXPECT_TRUE(board->canvas()->hasHint());
    EXPECT_TRUE(board->hint()->text().contains(QStringLiteral("robot shows the stroke")));
    EXPECT_TRUE(QTest::qWaitFor([&] { return !board->canvas()->hintPlaying(); }, kWait));

    // The retry, after the hint; then the 竖.
    writeWithMouse(*board->canvas(), medianPoints("十", 0));
    ASSERT_TRUE(waitForGrade(*board));
    EXPECT_TRUE(board->headline()->text().contains(QStringLiteral("Accepted")))
        << board->hint()->text().toStdString();
    EXPECT_FALSE(board->canvas()->hasHint());
    EXPECT_EQ(board->quiz().currentStroke(), 1);
    EXPECT_TRUE(board->prompt()->text().contains(QStringLiteral("Stroke 2 of 2")));
    EXPECT_FALSE(board->resultCard()->isVisible());
    writeWithMouse(*board->canvas(), medianPoints("十", 1));
    ASSERT_TRUE(waitForGrade(*board));
    EXPECT_TRUE(board->headline()->text().contains(QStringLiteral("Accepted")))
        << board->hint()->text().toStdString();

    ASSERT_TRUE(board->quiz().finished());
    ASSERT_TRUE(board->resultCard()->isVisible());
    const QString card = board->resultCard()->text();
    EXPECT_TRUE(card.contains(QStringLiteral("Result: 十")));
    EXPECT_TRUE(card.contains(QStringLiteral("accepted 2/2 · attempts 4"))) << card.toStdString();
    EXPECT_TRUE(card.contains(QStringLiteral("robot's hint")));
    EXPECT_TRUE(card.contains(QStringLiteral(" s")));  // the time taken
    const PracticeQuiz::Summary summary = board->quiz().summary();
    EXPECT_EQ(summary.accepted, 2);
    EXPECT_TRUE(summary.meanScore.has_value());  // 横's, by the tiny evaluator
    EXPECT_GT(summary.seconds, 0.0);
    const std::vector<PracticeAttempt>& attempts = session->practiceSessions().back().attempts;
    ASSERT_EQ(attempts.size(), 4u);
    EXPECT_EQ(attempts[0].problem, "wrong-order");
    EXPECT_EQ(attempts[1].problem, "backwards");
    EXPECT_TRUE(attempts[2].hinted);
    EXPECT_TRUE(attempts[2].accepted);
    EXPECT_EQ(attempts[3].type, "shu");
}

TEST(PracticeTest, AFingerWritesAtTheSlidersPressure) {
    const auto session = practiceSession("practice_touch");
    const auto board = shownBoard(*session);
    board->startStroke(characterIndex("十"), 0);
    board->canvas()->setMousePressure(0.8);
    // A touch screen without pressure, its events sent to the sheet as the window would. (Not
    // QTest::createTouchDevice: the device it registers is cleaned up after the test's
    // application is gone, which crashes at exit.)
    QTouchDevice finger;
    finger.setType(QTouchDevice::TouchScreen);
    finger.setCapabilities(QTouchDevice::Position);
    PracticeCanvas& canvas = *board->canvas();
    const std::vector<grading::PathPoint> points = medianPoints("十", 0);
    const auto touch = [&](QEvent::Type type, Qt::TouchPointState state,
                           const grading::PathPoint& p) {
        QTouchEvent::TouchPoint point(0);
        point.setState(state);
        point.setPos(canvas.toWidget(p.x, p.y));
        QTouchEvent event(type, &finger, Qt::NoModifier, state, {point});
        QCoreApplication::sendEvent(&canvas, &event);
    };
    touch(QEvent::TouchBegin, Qt::TouchPointPressed, points.front());
    for (std::size_t i = 1; i < points.size(); ++i) {
        touch(QEvent::TouchUpdate, Qt::TouchPointMoved, points[i]);
    }
    touch(QEvent::TouchEnd, Qt::TouchPointReleased, points.back());
    ASSERT_TRUE(waitForGrade(*board));
    EXPECT_EQ(canvas.lastInput(), PracticeCanvas::Input::Touch);
    ASSERT_FALSE(canvas.lastStroke().empty());
    EXPECT_DOUBLE_EQ(canvas.lastStroke().front().pressure, 0.8);
    EXPECT_TRUE(board->headline()->text().contains(QStringLiteral("Accepted")))
        << board->hint()->text().toStdString();
}

TEST(PracticeTest, TheMainWindowHasAPracticePanel) {
    test::uiTestApplication();
    MainWindow window(defaultDataset());
    ASSERT_NE(window.practicePanel(), nullptr);
    QDockWidget* dock = window.findChild<QDockWidget*>(QStringLiteral("practiceDock"));
    ASSERT_NE(dock, nullptr);
    EXPECT_EQ(dock->widget(), window.practicePanel());
}

TEST(PracticeTest, ThePanelKeepsAHistoryExportsItAndTheProjectKeepsIt) {
    auto session = practiceSession("practice_panel");
    auto owned = std::make_unique<PracticePanel>(*session);
    PracticePanel& panel = *owned;
    panel.resize(1400, 700);
    panel.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&panel));
    EXPECT_FALSE(panel.practiseCharacter(QStringLiteral("ab")));
    EXPECT_FALSE(panel.statusLabel()->text().isEmpty());
    panel.studentEdit()->setText(QStringLiteral("Li Ming"));
    session->setPracticeStudent(QStringLiteral("Li Ming"));
    ASSERT_TRUE(panel.practiseType(StrokeClass::Heng));
    panel.pressureSlider()->setValue(70);
    EXPECT_DOUBLE_EQ(panel.board()->canvas()->mousePressure(), 0.7);
    PracticeBoard& board = *panel.board();
    const CharacterRecord& character = *board.character();
    const int stroke = board.quiz().currentStroke();
    const grading::Path median =
        grading::resampleEvenly(grading::toPath(character.strokes.at(stroke).median), 20);
    for (int attempt = 0; attempt < 2; ++attempt) {
        board.restart();
        writeWithMouse(*board.canvas(), median);
        ASSERT_TRUE(waitForGrade(board));
    }
    EXPECT_EQ(panel.history()->pointCount(), 2);

    const auto folder = calligraphy::testing::freshFolder("practice_panel_files");
    const QString csv = QString::fromStdString((folder / "practice.csv").string());
    ASSERT_TRUE(panel.exportCsv(csv));
    QFile file(csv);
    ASSERT_TRUE(file.open(QIODevice::ReadOnly));
    const QString text = QString::fromUtf8(file.readAll());
    EXPECT_TRUE(text.startsWith(QStringLiteral("student,date,attempt,character,stroke,type")));
    EXPECT_EQ(text.count(QStringLiteral("Li Ming,")), 2);

    // Saved with the project and opened again in another studio.
    const QString project = QString::fromStdString((folder / "project").string());
    session->saveProject(project, true);
    owned.reset();
    session.reset();  // its lock on the project folder goes with it
    const auto other = practiceSession("practice_panel_other");
    other->openProject(project);
    ASSERT_TRUE(QTest::qWaitFor([&] { return !other->practiceSessions().empty(); }, kWait));
    EXPECT_EQ(other->practiceSessions().front().student, "Li Ming");
    EXPECT_EQ(other->practiceSessions().front().attempts.size(), 2u);
}

}  // namespace
}  // namespace calligraphy::ui
