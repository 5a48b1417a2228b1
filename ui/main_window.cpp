// SPDX-License-Identifier: Apache-2.0
#include "main_window.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QFile>
#include <QFileDialog>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QStatusBar>

#include "arm/arm_panel.h"
#include "character_writing/characters_panel.h"
#include "dataset/dataset_browser.h"
#include "dataset/stroke_detail_panel.h"
#include "evaluator/evaluator_panel.h"
#include "evolution/evolution_panel.h"
#include "gallery/gallery_panel.h"
#include "language.h"
#include "practice/practice_panel.h"
#include "session/studio_session.h"
#include "studio_identity.h"
#include "teaching/teaching_window.h"

// The licence texts live in this static library's resources, whose initialiser the linker would
// otherwise drop as unused (Q_INIT_RESOURCE must be called from the global namespace).
static void initLicenceResources() {
    Q_INIT_RESOURCE(licences);
}

namespace calligraphy::ui {

namespace {

// Bump when the set of docks changes, so that an old saved state is ignored rather than
// half-applied (QMainWindow::restoreState refuses a state of another version).
// 2: evaluator, evolution, gallery; 3: the 3D arm; 4: characters; 5: practice.
constexpr int kLayoutVersion = 5;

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

    session_ = new StudioSession(dataset_, this);
    connect(session_, &StudioSession::workFailed, this, &MainWindow::showWorkError);
    connect(session_, &StudioSession::projectSaved, this, [this](const QString& folder) {
        statusBar()->showMessage(tr("Project saved to %1").arg(folder), 5000);
    });
    connect(session_, &StudioSession::exportStarted, this, [this](const QString& path) {
        statusBar()->showMessage(tr("Exporting %1…").arg(path));
    });
    connect(session_, &StudioSession::exported, this, [this](const QString& path) {
        statusBar()->showMessage(tr("Exported %1").arg(path), 5000);
    });
    connect(session_, &StudioSession::projectOpened, this, [this](const QString& folder) {
        statusBar()->showMessage(tr("Project %1 opened").arg(folder), 5000);
        setWindowTitle(tr("Calligraphy Studio — %1").arg(QDir(folder).dirName()));
    });

    browser_ = new DatasetBrowser(dataset_);
    details_ = new StrokeDetailPanel(dataset_);
    connect(browser_, &DatasetBrowser::strokeSelected, details_, &StrokeDetailPanel::showStroke);
    connect(browser_, &DatasetBrowser::selectionCleared, details_, &StrokeDetailPanel::clear);

    browserDock_ = addPanel(browser_, tr("Dataset browser"), QStringLiteral("datasetBrowserDock"));
    detailsDock_ = addPanel(details_, tr("Stroke details"), QStringLiteral("strokeDetailsDock"));
    evaluator_ = new EvaluatorPanel(*session_);
    evaluatorDock_ = addPanel(evaluator_, tr("Evaluator"), QStringLiteral("evaluatorDock"));
    evolution_ = new EvolutionPanel(*session_);
    evolutionDock_ = addPanel(evolution_, tr("Evolution"), QStringLiteral("evolutionDock"));
    gallery_ = new GalleryPanel(*session_);
    galleryDock_ = addPanel(gallery_, tr("Gallery"), QStringLiteral("galleryDock"));
    arm_ = new ArmPanel(*session_);
    armDock_ = addPanel(arm_, tr("3D arm"), QStringLiteral("armDock"));
    characters_ = new CharactersPanel(*session_);
    charactersDock_ = addPanel(characters_, tr("Characters"), QStringLiteral("charactersDock"));
    practice_ = new PracticePanel(*session_);
    practiceDock_ = addPanel(practice_, tr("Practice"), QStringLiteral("practiceDock"));
    connect(characters_, &CharactersPanel::watchRequested, this,
            [this](const WritingSetup& setup, const WritingMotion& motion, const QString& label) {
                arm_->showMotion(setup, motion, label);
                armDock_->raise();
                arm_->playAction()->setChecked(true);
            });
    connect(characters_, &CharactersPanel::teachRequested, this,
            [this](int index) { openCharacterTeaching(index); });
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

std::vector<QDockWidget*> MainWindow::docks() const {
    return {browserDock_, detailsDock_, evaluatorDock_,  evolutionDock_,
            galleryDock_, armDock_,     charactersDock_, practiceDock_};
}

void MainWindow::createMenus() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    QAction* open = file->addAction(tr("&Open project…"), this, &MainWindow::chooseProjectToOpen);
    open->setShortcut(QKeySequence::Open);
    QAction* openRun =
        file->addAction(tr("Open &run folder…"), this, &MainWindow::chooseRunFolderToOpen);
    openRun->setObjectName(QStringLiteral("openRunFolder"));
    openRun->setToolTip(
        tr("Load what `--batch run` or `--batch learn` wrote: evaluators, every class's "
           "history, gallery and checkpoint"));
    QAction* save = file->addAction(tr("&Save project"), this, [this] {
        if (session_->projectFolder().isEmpty()) {
            chooseProjectToSave();
        } else {
            saveProject(session_->projectFolder());
        }
    });
    save->setShortcut(QKeySequence::Save);
    QAction* saveAs =
        file->addAction(tr("Save project &as…"), this, &MainWindow::chooseProjectToSave);
    saveAs->setShortcut(QKeySequence::SaveAs);
    file->addSeparator();
    QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
    quit->setShortcut(QKeySequence::Quit);
    quit->setMenuRole(QAction::QuitRole);

    QMenu* evaluators = menuBar()->addMenu(tr("&Evaluators"));
    evaluators->addAction(evaluator_->trainAction());
    evaluators->addAction(evaluator_->stopAction());
    evaluators->addAction(evaluator_->verifyAction());
    evaluators->addAction(evaluator_->scoreFileAction());
    QMenu* learning = menuBar()->addMenu(tr("&Learning"));
    for (QAction* action : {evolution_->startAction(), evolution_->pauseAction(),
                            evolution_->stopAction(), evolution_->continueAction()}) {
        learning->addAction(action);
    }
    learning->addSeparator();
    learning->addAction(gallery_->resampleAction());
    learning->addAction(arm_->playAction());

    viewMenu_ = menuBar()->addMenu(tr("&View"));
    for (QDockWidget* dock : docks()) {
        // The dock's own action follows its visibility both ways and is named after its title.
        viewMenu_->addAction(dock->toggleViewAction());
    }
    viewMenu_->addSeparator();
    QAction* teaching =
        viewMenu_->addAction(tr("&Teaching mode"), this, [this] { openTeachingMode(); });
    teaching->setShortcut(Qt::Key_F11);
    teaching->setToolTip(
        tr("The learned stroke full screen, written slowly on a practice grid, "
           "for a class (F11; Esc leaves)"));
    QMenu* language = viewMenu_->addMenu(tr("&Language"));
    auto* languages = new QActionGroup(language);
    // Each language is named in itself, as language menus do, so anyone can find their own.
    const QString current = savedLanguage();
    for (const auto& [name, code] : {std::pair<QString, QString>{tr("System language"), QString()},
                                     {QStringLiteral("English"), QStringLiteral("en")},
                                     {QStringLiteral("简体中文"), QStringLiteral("zh_CN")}}) {
        QAction* action = language->addAction(name);
        action->setCheckable(true);
        action->setChecked(code == current);
        languages->addAction(action);
        connect(action, &QAction::triggered, this, [this, code = code, name = name] {
            saveLanguage(code);
            statusBar()->showMessage(tr("The studio will speak %1 from its next start.").arg(name),
                                     8000);
        });
    }
    viewMenu_->addSeparator();
    viewMenu_->addAction(tr("&Reset layout"), this, &MainWindow::resetLayout);

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    QAction* about = help->addAction(tr("&About Calligraphy Studio"), this, &MainWindow::showAbout);
    about->setMenuRole(QAction::AboutRole);
    help->addAction(tr("About &Qt"), qApp, &QApplication::aboutQt);
}

void MainWindow::resetLayout() {
    for (QDockWidget* dock : docks()) {
        dock->setFloating(false);
        dock->show();
    }
    addDockWidget(Qt::LeftDockWidgetArea, browserDock_);
    splitDockWidget(browserDock_, detailsDock_, Qt::Horizontal);
    // The work panels share the browser's place as tabs, the evolution in front: one panel at
    // a time gets the room its charts need; any of them can be dragged out beside the others.
    tabifyDockWidget(browserDock_, evaluatorDock_);
    tabifyDockWidget(evaluatorDock_, evolutionDock_);
    tabifyDockWidget(evolutionDock_, galleryDock_);
    tabifyDockWidget(galleryDock_, armDock_);
    tabifyDockWidget(armDock_, charactersDock_);
    tabifyDockWidget(charactersDock_, practiceDock_);
    evolutionDock_->raise();
    // The thumbnails get most of the width; the details need about a third.
    resizeDocks({browserDock_, detailsDock_}, {width() * 3 / 4, width() / 4}, Qt::Horizontal);
}

TeachingWindow* MainWindow::openTeachingMode(bool fullScreen) {
    if (teaching_ == nullptr) {
        teaching_ = new TeachingWindow(*session_, this);
    }
    teaching_->showRun(static_cast<int>(session_->runs().size()) - 1);
    if (fullScreen) {
        teaching_->showFullScreen();
    } else {
        teaching_->show();
    }
    teaching_->raise();
    return teaching_;
}

TeachingWindow* MainWindow::openCharacterTeaching(int index, bool fullScreen) {
    TeachingWindow* teaching = openTeachingMode(fullScreen);
    if (characters_->written()) {
        teaching->showCharacter(*characters_->written(), index);
    }
    return teaching;
}

void MainWindow::showWorkError(const QString& what, const QString& reason) {
    lastError_ = what + QStringLiteral(": ") + reason;
    auto* box = new QMessageBox(QMessageBox::Warning, what, reason, QMessageBox::Ok, this);
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->setWindowModality(Qt::WindowModal);
    box->open();  // not exec(): the event loop, and the workers' progress, go on
}

void MainWindow::openProject(const QString& folder) {
    session_->openProject(folder);
}

void MainWindow::saveProject(const QString& folder) {
    session_->setLearnSettings(evolution_->settings());
    session_->saveProject(folder);
}

void MainWindow::openRunFolder(const QString& folder) {
    session_->openRunFolder(folder);
}

void MainWindow::chooseRunFolderToOpen() {
    const QString folder = QFileDialog::getExistingDirectory(
        this, tr("Open a run folder (--batch run --out DIR, or --batch learn --out RUN)"));
    if (!folder.isEmpty()) {
        openRunFolder(folder);
    }
}

void MainWindow::chooseProjectToOpen() {
    const QString folder = QFileDialog::getExistingDirectory(this, tr("Open project"));
    if (!folder.isEmpty()) {
        openProject(folder);
    }
}

void MainWindow::chooseProjectToSave() {
    const QString folder = QFileDialog::getExistingDirectory(this, tr("Save project to a folder"),
                                                             session_->projectFolder());
    if (!folder.isEmpty()) {
        saveProject(folder);
    }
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
    const bool hasWork = !session_->runs().empty() || !session_->evaluatorClasses().empty() ||
                         !session_->practiceSessions().empty();
    QString folder = session_->projectFolder();
    if (hasWork && folder.isEmpty()) {
        const auto answer = QMessageBox::question(
            this, tr("Calligraphy Studio"),
            tr("Save the trained evaluators and learning runs as a project before closing?"),
            QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
        if (answer == QMessageBox::Cancel) {
            event->ignore();
            return;
        }
        if (answer == QMessageBox::Save) {
            folder = QFileDialog::getExistingDirectory(this, tr("Save project to a folder"));
            if (folder.isEmpty()) {
                event->ignore();
                return;
            }
        }
    }
    // A learning run is stopped after its current generation and keeps its state; saved into
    // the project, it continues from there when the project is opened again.
    session_->shutDown();
    if (hasWork && !folder.isEmpty()) {
        session_->setLearnSettings(evolution_->settings());
        session_->saveProject(folder, true);
    }
    saveLayout();
    QMainWindow::closeEvent(event);
}

void MainWindow::showAbout() {
    auto* box = new QMessageBox(this);
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->setWindowTitle(tr("About Calligraphy Studio"));
    box->setIconPixmap(windowIcon().pixmap(64));
    box->setText(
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
           "the studio's dataset.</p>"
           "<p><b>Licence.</b> Calligraphy Studio itself is free software under the "
           "<b>Apache License 2.0</b>; the data above keep their own licences. The licence "
           "texts are under Show Details.</p>"));
    // The licence texts themselves, embedded from LICENSE and resources/dataset/
    // (ui/licences.qrc).
    initLicenceResources();
    QString licences;
    for (const QString& name :
         {QStringLiteral(":/licences/LICENSE"), QStringLiteral(":/licences/ARPHICPL.TXT"),
          QStringLiteral(":/licences/CNCHAR-LICENSE.txt")}) {
        QFile file(name);
        if (file.open(QIODevice::ReadOnly)) {
            licences += QString::fromUtf8(file.readAll()) + QStringLiteral("\n\n");
        }
    }
    box->setDetailedText(licences);
    box->open();
}

}  // namespace calligraphy::ui
