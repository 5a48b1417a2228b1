#include "main_window.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QStatusBar>

#include "dataset/dataset_browser.h"
#include "dataset/stroke_detail_panel.h"
#include "studio_identity.h"

namespace calligraphy::ui {

namespace {

// Bump when the set of docks changes, so that an old saved state is ignored rather than
// half-applied (QMainWindow::restoreState refuses a state of another version).
constexpr int kLayoutVersion = 1;

const QString kGeometryKey = QStringLiteral("mainWindow/geometry");
const QString kStateKey = QStringLiteral("mainWindow/state");

}  // namespace

MainWindow::MainWindow(const StrokeDataset& dataset, QWidget* parent)
    : QMainWindow(parent), dataset_(dataset) {
    setWindowTitle(tr("Calligraphy Studio"));
    setDockNestingEnabled(true);
    // The panels are all docks, so that any of them can be moved, stacked or floated; the
    // window has no fixed central widget.
    setCentralWidget(nullptr);

    browser_ = new DatasetBrowser(dataset_);
    details_ = new StrokeDetailPanel(dataset_);
    connect(browser_, &DatasetBrowser::strokeSelected, details_, &StrokeDetailPanel::showStroke);
    connect(browser_, &DatasetBrowser::selectionCleared, details_, &StrokeDetailPanel::clear);

    browserDock_ = addPanel(browser_, tr("Dataset browser"), QStringLiteral("datasetBrowserDock"));
    detailsDock_ = addPanel(details_, tr("Stroke details"), QStringLiteral("strokeDetailsDock"));
    createMenus();

    const QLocale locale;
    //: Status bar: %1 characters and %2 strokes (all, classified or not) in the dataset.
    statusBar()->addPermanentWidget(
        new QLabel(tr("%1 characters · %2 strokes loaded")
                       .arg(locale.toString(static_cast<qulonglong>(dataset_.characters().size())),
                            locale.toString(static_cast<qulonglong>(dataset_.strokeCount())))));

    resize(1400, 900);
    resetLayout();
    restoreLayout();
}

QDockWidget* MainWindow::addPanel(QWidget* panel, const QString& title, const QString& objectName) {
    auto* dock = new QDockWidget(title, this);
    // saveState/restoreState find docks by objectName.
    dock->setObjectName(objectName);
    dock->setWidget(panel);
    addDockWidget(Qt::LeftDockWidgetArea, dock);
    return dock;
}

void MainWindow::createMenus() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
    quit->setShortcut(QKeySequence::Quit);
    quit->setMenuRole(QAction::QuitRole);

    viewMenu_ = menuBar()->addMenu(tr("&View"));
    for (QDockWidget* dock : {browserDock_, detailsDock_}) {
        // The dock's own action follows its visibility both ways and is named after its title.
        viewMenu_->addAction(dock->toggleViewAction());
    }
    viewMenu_->addSeparator();
    viewMenu_->addAction(tr("&Reset layout"), this, &MainWindow::resetLayout);

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    QAction* about = help->addAction(tr("&About Calligraphy Studio"), this, &MainWindow::showAbout);
    about->setMenuRole(QAction::AboutRole);
    help->addAction(tr("About &Qt"), qApp, &QApplication::aboutQt);
}

void MainWindow::resetLayout() {
    for (QDockWidget* dock : {browserDock_, detailsDock_}) {
        dock->setFloating(false);
        dock->show();
    }
    addDockWidget(Qt::LeftDockWidgetArea, browserDock_);
    splitDockWidget(browserDock_, detailsDock_, Qt::Horizontal);
    // The thumbnails get most of the width; the details need about a third.
    resizeDocks({browserDock_, detailsDock_}, {width() * 2 / 3, width() / 3}, Qt::Horizontal);
}

void MainWindow::restoreLayout() {
    const QSettings settings(organizationName(), applicationName());
    restoreGeometry(settings.value(kGeometryKey).toByteArray());
    restoreState(settings.value(kStateKey).toByteArray(), kLayoutVersion);
}

void MainWindow::saveLayout() const {
    QSettings settings(organizationName(), applicationName());
    settings.setValue(kGeometryKey, saveGeometry());
    settings.setValue(kStateKey, saveState(kLayoutVersion));
}

void MainWindow::closeEvent(QCloseEvent* event) {
    saveLayout();
    QMainWindow::closeEvent(event);
}

void MainWindow::showAbout() {
    QMessageBox::about(
        this, tr("About Calligraphy Studio"),
        tr("<h3>Calligraphy Studio</h3>"
           "<p>A studio in which a simulated robot arm learns to write Chinese brush strokes: "
           "a convolutional auto-encoder per stroke class judges how well a stroke is written, "
           "and differential evolution improves the robot's trajectories, after Gao et al., "
           "<i>A data-driven robotic Chinese calligraphy system using convolutional "
           "auto-encoder and differential evolution</i> (Knowledge-Based Systems, 2019).</p>"
           "<p><b>Data.</b> Stroke outlines and medians come from <i>hanzi-writer-data</i> "
           "(via Make Me a Hanzi, extracted from fonts by Arphic Technology), distributed under "
           "the <b>Arphic Public License</b>. Stroke names come from <i>cnchar</i> and "
           "<i>cnchar-order</i>, under the <b>MIT License</b>. Both licence texts ship with "
           "the studio's dataset.</p>"));
}

}  // namespace calligraphy::ui
