// SPDX-License-Identifier: Apache-2.0
// The main window: its docks, View menu and status bar, a dock layout that survives closing the
// studio and starting it again (in throwaway settings, ui_test_application.h), its seed boxes,
// and `calligraphy-studio PATH` opening a project, a learn folder or a run folder.

#include <gtest/gtest.h>

#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <filesystem>
#include <limits>
#include <memory>

#include "core/atomic_file.h"
#include "core/settings_table.h"
#include "evolution/evolution_panel.h"
#include "learning/learning_run_folder.h"
#include "learning/studio_project.h"
#include "main_window.h"
#include "session/studio_session.h"
#include "strokes/dataset_file.h"
#include "studio_app.h"
#include "support/short_run.h"
#include "ui_test_application.h"
#include "widgets/setting_spin_box.h"

namespace calligraphy::ui {
namespace {

const QString kBrowserDock = QStringLiteral("datasetBrowserDock");
const QString kDetailsDock = QStringLiteral("strokeDetailsDock");

std::unique_ptr<MainWindow> openWindow() {
    test::uiTestApplication();
    auto window = std::make_unique<MainWindow>(defaultDataset());
    window->show();
    EXPECT_TRUE(QTest::qWaitForWindowExposed(window.get()));
    return window;
}

QDockWidget* dock(const MainWindow& window, const QString& name) {
    return window.findChild<QDockWidget*>(name);
}

QMenu* menu(const MainWindow& window, const QString& title) {
    for (QAction* action : window.menuBar()->actions()) {
        if (action->text() == title) {
            return action->menu();
        }
    }
    return nullptr;
}

TEST(MainWindowTest, HasTheMenusAndAToggleForEachDock) {
    const auto window = openWindow();
    ASSERT_NE(menu(*window, QStringLiteral("&File")), nullptr);
    ASSERT_NE(menu(*window, QStringLiteral("&Help")), nullptr);
    QMenu* view = menu(*window, QStringLiteral("&View"));
    ASSERT_NE(view, nullptr);
    for (const QString& name : {kBrowserDock, kDetailsDock}) {
        QDockWidget* panel = dock(*window, name);
        ASSERT_NE(panel, nullptr) << name.toStdString();
        EXPECT_TRUE(view->actions().contains(panel->toggleViewAction())) << name.toStdString();
        EXPECT_TRUE(panel->isVisible());
    }
    QStringList titles;
    for (QAction* action : view->actions()) {
        titles << action->text();
    }
    EXPECT_TRUE(titles.contains(QStringLiteral("&Reset layout"))) << titles.join(',').toStdString();
}

TEST(MainWindowTest, StatusBarCountsTheDataset) {
    const auto window = openWindow();
    QStringList texts;
    for (const QLabel* label : window->statusBar()->findChildren<QLabel*>()) {
        texts << label->text();
    }
    const QLocale locale;
    const QString expected =
        QStringLiteral("%1 characters · %2 strokes loaded")
            .arg(locale.toString(static_cast<qulonglong>(defaultDataset().characters().size())),
                 locale.toString(static_cast<qulonglong>(defaultDataset().strokeCount())));
    EXPECT_TRUE(texts.contains(expected)) << texts.join('|').toStdString();
}

TEST(MainWindowTest, DockLayoutSurvivesARestart) {
    {
        const auto window = openWindow();
        dock(*window, kDetailsDock)->toggleViewAction()->trigger();  // as View ▸ Stroke details
        EXPECT_FALSE(dock(*window, kDetailsDock)->isVisible());
        window->close();  // saves the layout
    }
    {
        const auto window = openWindow();
        EXPECT_FALSE(dock(*window, kDetailsDock)->isVisible());
        EXPECT_TRUE(dock(*window, kBrowserDock)->isVisible());

        window->resetLayout();
        EXPECT_TRUE(dock(*window, kDetailsDock)->isVisible());
        window->close();
    }
    {
        const auto window = openWindow();
        EXPECT_TRUE(dock(*window, kDetailsDock)->isVisible());
        EXPECT_TRUE(dock(*window, kBrowserDock)->isVisible());
    }
}

// The seed boxes hold the table's whole seed range (0 … 2^62), beyond a QSpinBox's int: a seed
// set, typed or stepped above 2^31 reads back as it is.
TEST(MainWindowTest, TheSeedBoxesHoldTheTablesSeedRange) {
    const auto window = openWindow();
    EvolutionPanel* panel = window->evolutionPanel();
    LearnSettings settings = panel->settings();
    settings.seed = (std::uint64_t{1} << 40) + 3;
    panel->setSettings(settings);
    EXPECT_EQ(panel->settings().seed, settings.seed);

    auto* learnSeed = window->findChild<SeedSpinBox*>(QStringLiteral("learnSeed"));
    ASSERT_NE(learnSeed, nullptr);
    EXPECT_EQ(learnSeed->minimum(), 0u);
    EXPECT_EQ(learnSeed->maximum(), static_cast<std::uint64_t>(settings::kMaxSeed));
    QSignalSpy changed(learnSeed, &SeedSpinBox::valueChanged);
    learnSeed->selectAll();
    QTest::keyClicks(learnSeed, QStringLiteral("4611686018427387904"));  // 2^62, typed
    EXPECT_EQ(panel->settings().seed, std::uint64_t{1} << 62);
    EXPECT_FALSE(changed.isEmpty());
    QTest::keyClick(learnSeed, Qt::Key_0);  // a digit more is beyond the range: refused
    EXPECT_EQ(learnSeed->text(), QStringLiteral("4611686018427387904"));
    QTest::keyClick(learnSeed, Qt::Key_Up);  // saturates at the top
    EXPECT_EQ(panel->settings().seed, std::uint64_t{1} << 62);
    QTest::keyClick(learnSeed, Qt::Key_Down);
    EXPECT_EQ(panel->settings().seed, (std::uint64_t{1} << 62) - 1);
    EXPECT_EQ(learnSeed->text(), QStringLiteral("4611686018427387903"));
    learnSeed->setValue(std::numeric_limits<std::uint64_t>::max());  // clamped to the range
    EXPECT_EQ(learnSeed->value(), static_cast<std::uint64_t>(settings::kMaxSeed));

    auto* gallerySeed = window->findChild<SeedSpinBox*>(QStringLiteral("gallerySeed"));
    ASSERT_NE(gallerySeed, nullptr);
    EXPECT_EQ(gallerySeed->value(), 1u);
    gallerySeed->setValue(std::uint64_t{5} << 32);
    EXPECT_EQ(gallerySeed->value(), std::uint64_t{5} << 32);
    EXPECT_EQ(gallerySeed->text(), QStringLiteral("21474836480"));
}

// `calligraphy-studio PATH`: the path among the arguments, Qt's and --lang's aside.
TEST(MainWindowTest, ThePathToOpenIsTheFirstArgumentThatIsNotAnOption) {
    const QString program = QStringLiteral("calligraphy-studio");
    EXPECT_EQ(pathToOpen({program}), QString());
    EXPECT_EQ(pathToOpen({program, QStringLiteral("/p/run")}), QStringLiteral("/p/run"));
    EXPECT_EQ(pathToOpen({program, QStringLiteral("--lang"), QStringLiteral("zh_CN"),
                          QStringLiteral("proj")}),
              QStringLiteral("proj"));
    EXPECT_EQ(pathToOpen(
                  {program, QStringLiteral("--lang=en"), QStringLiteral("a"), QStringLiteral("b")}),
              QStringLiteral("a"));
}

// Started with a path, the window opens it as File ▸ Open does: a project by its folder or its
// project.json, a `learn` folder with its run; a path that is neither is named.
TEST(MainWindowTest, StartedWithAPathItOpensTheProjectOrRunFolder) {
    const auto window = openWindow();
    StudioSession& session = window->session();
    const LearnState state = calligraphy::testing::shortPaperRun(4, 4, 1, 2);

    QTemporaryDir project;
    ASSERT_TRUE(project.isValid());
    StudioProject contents;
    contents.runs = {state};
    contents.learnSettings = state.settings;
    writeStudioProject(project.path().toStdString(), contents);
    {
        QSignalSpy opened(&session, &StudioSession::projectOpened);
        openPath(*window, project.path());
        ASSERT_TRUE(opened.wait(20000));
        EXPECT_EQ(session.projectFolder(), project.path());
        ASSERT_EQ(session.runs().size(), 1u);
        EXPECT_EQ(window->evolutionPanel()->settings().fitness, FitnessKind::Paper);
    }
    {
        QSignalSpy opened(&session, &StudioSession::projectOpened);
        openPath(*window, project.filePath(QStringLiteral("project.json")));
        ASSERT_TRUE(opened.wait(20000));
        EXPECT_EQ(session.projectFolder(), project.path());
    }

    QTemporaryDir learn;  // what `--batch learn --out RUN --stop-after 2` leaves
    ASSERT_TRUE(learn.isValid());
    const std::filesystem::path classFolder =
        learningClassFolder(learn.path().toStdString(), StrokeClass::Na);
    std::filesystem::create_directories(classFolder);
    writeLearningCheckpoint(classFolder, state);
    {
        QSignalSpy opened(&session, &StudioSession::projectOpened);
        openPath(*window, learn.path());
        ASSERT_TRUE(opened.wait(20000));
        ASSERT_EQ(session.runs().size(), 1u);
        EXPECT_EQ(session.runs()[0].state.settings, state.settings);
        EXPECT_EQ(session.runs()[0].state.population.generation, 2);
    }

    openPath(*window, learn.filePath(QStringLiteral("no-such-project")));
    EXPECT_TRUE(window->lastErrorText().contains(QStringLiteral("no such file or folder")))
        << window->lastErrorText().toStdString();
    writeFileAtomically(learn.filePath(QStringLiteral("notes.txt")).toStdString(),
                        std::string("not a project"));
    openPath(*window, learn.filePath(QStringLiteral("notes.txt")));
    EXPECT_TRUE(window->lastErrorText().contains(QStringLiteral("a project folder")))
        << window->lastErrorText().toStdString();
}

}  // namespace
}  // namespace calligraphy::ui
