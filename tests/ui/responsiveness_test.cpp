// SPDX-License-Identifier: Apache-2.0
// How long the GUI thread stalls while a learning run goes at full speed at the paper's
// population (Np = 60, l = 8, kinematic writer) with the Evolution panel on screen: a 5 ms
// QTimer probe records the longest gap between its ticks. The figure is printed (the
// target is under 50 ms); the assertion is deliberately loose (1 s), because a shared CI machine
// can pause any process for a while, and a test must not flake.

#include <gtest/gtest.h>

#include <QAction>
#include <QElapsedTimer>
#include <QTest>
#include <QTimer>
#include <algorithm>
#include <cstdio>

#include "evolution/evolution_panel.h"
#include "evolution/fitness_chart.h"
#include "main_window.h"
#include "session/studio_session.h"
#include "strokes/dataset_file.h"
#include "tiny_evaluator.h"
#include "ui_test_application.h"

namespace calligraphy::ui {
namespace {

TEST(ResponsivenessTest, TheGuiThreadKeepsTickingWhileLearningRunsAtFullSpeed) {
    test::uiTestApplication();
    MainWindow window(defaultDataset());
    window.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
    StrokeEvaluator evaluator = test::tinyEvaluator();
    window.session().addEvaluator(evaluator);
    LearnSettings settings;                 // the paper's Np = 60, l = 8, T = 6
    settings.fitness = FitnessKind::Paper;  // no stroke-type classifier to train: quick
    settings.generations = 100000;
    window.evolutionPanel()->setSettings(settings);
    window.evolutionPanel()->startAction()->trigger();
    ASSERT_TRUE(QTest::qWaitFor([&] { return window.evolutionPanel()->chart()->pointCount() >= 1; },
                                60000));

    QElapsedTimer clock;
    clock.start();
    qint64 last = 0, longest = 0, ticks = 0;
    QTimer probe;
    probe.setTimerType(Qt::PreciseTimer);
    probe.setInterval(5);
    QObject::connect(&probe, &QTimer::timeout, [&] {
        const qint64 now = clock.nsecsElapsed();
        if (ticks > 0) {
            longest = std::max(longest, now - last);
        }
        last = now;
        ++ticks;
    });
    const int before = window.evolutionPanel()->chart()->pointCount();
    probe.start();
    QTest::qWait(4000);
    probe.stop();
    const int generations = window.evolutionPanel()->chart()->pointCount() - before;
    window.evolutionPanel()->stopAction()->trigger();
    ASSERT_TRUE(QTest::qWaitFor([&] { return !window.session().isLearning(); }, 10000));

    std::printf(
        "GUI thread: longest stall %.1f ms over %lld ticks of a 5 ms timer in 4 s, while "
        "%d generations (Np = 60, l = 8) were learnt and charted\n",
        static_cast<double>(longest) / 1e6, static_cast<long long>(ticks), generations);
    EXPECT_GT(generations, 0);
    EXPECT_LT(longest, 1000 * 1000 * 1000LL);
}

}  // namespace
}  // namespace calligraphy::ui
