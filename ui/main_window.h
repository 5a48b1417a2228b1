#pragma once

#include <QMainWindow>
#include <vector>

#include "strokes/stroke_dataset.h"

class QDockWidget;
class QMenu;

namespace calligraphy::ui {

class DatasetBrowser;
class StrokeDetailPanel;

/// The studio's main window: menus, a status bar, and the panels as dock widgets.
///
/// The dock layout and window geometry are saved in QSettings (organisation
/// "CalligraphyStudio", application "Calligraphy Studio", keys mainWindow/…) when the window
/// closes and restored when one is made; View ▸ Reset layout brings back the default.
class MainWindow : public QMainWindow {
    Q_OBJECT

  public:
    /// `dataset` must outlive the window.
    explicit MainWindow(const StrokeDataset& dataset, QWidget* parent = nullptr);

    DatasetBrowser* datasetBrowser() const { return browser_; }
    StrokeDetailPanel* strokeDetails() const { return details_; }

    /// Writes the geometry and dock layout to QSettings (closeEvent does it too).
    void saveLayout() const;

  public slots:
    /// Every panel docked where it starts out, visible, with its default size.
    void resetLayout();

  protected:
    void closeEvent(QCloseEvent* event) override;

  private:
    QDockWidget* addPanel(QWidget* panel, const QString& title, const QString& objectName);
    void createMenus();
    void restoreLayout();
    void showAbout();

    const StrokeDataset& dataset_;
    DatasetBrowser* browser_ = nullptr;
    StrokeDetailPanel* details_ = nullptr;
    QDockWidget* browserDock_ = nullptr;
    QDockWidget* detailsDock_ = nullptr;
    QMenu* viewMenu_ = nullptr;
};

}  // namespace calligraphy::ui
