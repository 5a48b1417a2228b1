// The main window: its docks, View menu and status bar, and a dock layout that survives
// closing the studio and starting it again (in throwaway settings, ui_test_application.h).

#include <gtest/gtest.h>

#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QStatusBar>
#include <QTest>
#include <memory>

#include "main_window.h"
#include "strokes/dataset_file.h"
#include "ui_test_application.h"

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

}  // namespace
}  // namespace calligraphy::ui
