// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <QMainWindow>
#include <vector>

#include "strokes/stroke_dataset.h"

class QDockWidget;
class QMenu;

namespace calligraphy::ui {

class ArmPanel;
class CharactersPanel;
class DatasetBrowser;
class EvaluatorPanel;
class EvolutionPanel;
class GalleryPanel;
class PracticePanel;
class StrokeDetailPanel;
class StudioSession;
class TeachingWindow;

/// The studio's main window: menus, a status bar, and the panels as dock widgets.
///
/// The dock layout and window geometry are saved in QSettings (organisation
/// "CalligraphyStudio", application "Calligraphy Studio", keys mainWindow/…) when the window
/// closes and restored when one is made; View ▸ Reset layout brings back the default.
///
/// The window owns the StudioSession the panels work through. Closing it stops any training
/// or learning (a stopped run keeps its state) and, when the project has a folder, saves the
/// project there, so the run can be continued after reopening it.
class MainWindow : public QMainWindow {
    Q_OBJECT

  public:
    /// `dataset` must outlive the window.
    explicit MainWindow(const StrokeDataset& dataset, QWidget* parent = nullptr);

    DatasetBrowser* datasetBrowser() const { return browser_; }
    StrokeDetailPanel* strokeDetails() const { return details_; }
    EvaluatorPanel* evaluatorPanel() const { return evaluator_; }
    EvolutionPanel* evolutionPanel() const { return evolution_; }
    GalleryPanel* galleryPanel() const { return gallery_; }
    ArmPanel* armPanel() const { return arm_; }
    CharactersPanel* charactersPanel() const { return characters_; }
    PracticePanel* practicePanel() const { return practice_; }
    /// View ▸ Teaching mode: the latest run's stroke full screen (`fullScreen` false: as a
    /// normal window, for tests and screenshots). Returns the window.
    TeachingWindow* openTeachingMode(bool fullScreen = true);
    /// Teaching mode for character `index` of the Characters panel's written text, stroke by
    /// stroke (its Teach button).
    TeachingWindow* openCharacterTeaching(int index, bool fullScreen = true);
    StudioSession& session() const { return *session_; }

    /// Shows the reason a piece of work failed, in a window-modal message box that does not
    /// block the event loop. The last one shown stays readable for tests.
    void showWorkError(const QString& what, const QString& reason);
    const QString& lastErrorText() const { return lastError_; }

    /// Opens a project folder / saves to one (File ▸ Open project…, Save project as…).
    void openProject(const QString& folder);
    void saveProject(const QString& folder);
    /// Opens a `--batch run` or `learn` folder into the panels (File ▸ Open run folder…).
    void openRunFolder(const QString& folder);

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
    void chooseProjectToOpen();
    void chooseRunFolderToOpen();
    void chooseProjectToSave();
    std::vector<QDockWidget*> docks() const;

    const StrokeDataset& dataset_;
    StudioSession* session_ = nullptr;
    DatasetBrowser* browser_ = nullptr;
    StrokeDetailPanel* details_ = nullptr;
    EvaluatorPanel* evaluator_ = nullptr;
    EvolutionPanel* evolution_ = nullptr;
    GalleryPanel* gallery_ = nullptr;
    ArmPanel* arm_ = nullptr;
    CharactersPanel* characters_ = nullptr;
    PracticePanel* practice_ = nullptr;
    TeachingWindow* teaching_ = nullptr;
    QDockWidget* browserDock_ = nullptr;
    QDockWidget* detailsDock_ = nullptr;
    QDockWidget* evaluatorDock_ = nullptr;
    QDockWidget* evolutionDock_ = nullptr;
    QDockWidget* galleryDock_ = nullptr;
    QDockWidget* armDock_ = nullptr;
    QDockWidget* charactersDock_ = nullptr;
    QDockWidget* practiceDock_ = nullptr;
    QString lastError_;
    QMenu* viewMenu_ = nullptr;
};

}  // namespace calligraphy::ui
