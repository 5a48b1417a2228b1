// SPDX-License-Identifier: Apache-2.0
#include "evolution/evolution_panel.h"

#include <QAction>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSpinBox>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>

#include "core/settings_table.h"
#include "dataset/display_names.h"
#include "dataset/gray_image_conversion.h"
#include "evolution/fitness_chart.h"
#include "session/studio_session.h"
#include "strokes/training_sets.h"
#include "widgets/empty_state.h"
#include "widgets/image_grid.h"
#include "widgets/setting_spin_box.h"
#include "widgets/stroke_readout_text.h"

namespace calligraphy::ui {

namespace {

QToolButton* buttonFor(QAction* action) {
    auto* button = new QToolButton;
    button->setDefaultAction(action);
    button->setToolButtonStyle(Qt::ToolButtonTextOnly);
    return button;
}

QString fitnessCaption(const QString& what, const IndividualStroke& stroke) {
    //: Under a stroke of the Evolution panel: %1 which individual, %2 its fitness.
    return EvolutionPanel::tr("%1 · %2").arg(what).arg(stroke.fitness, 0, 'f', 2);
}

}  // namespace

EvolutionPanel::EvolutionPanel(StudioSession& session, QWidget* parent)
    : QWidget(parent), session_(session) {
    start_ = new QAction(tr("&Start learning"), this);
    start_->setShortcut(Qt::Key_F5);
    start_->setToolTip(tr("Start a new learning run of the chosen class with these settings (F5)"));
    pause_ = new QAction(tr("&Pause"), this);
    pause_->setShortcut(Qt::Key_F6);
    pause_->setCheckable(true);
    pause_->setToolTip(
        tr("Pause the run after the current generation; press again to resume (F6)"));
    stop_ = new QAction(tr("S&top"), this);
    stop_->setShortcut(Qt::SHIFT + Qt::Key_F5);
    stop_->setToolTip(tr("Stop the run; it keeps its state and can be continued (Shift+F5)"));
    continue_ = new QAction(tr("&Continue run"), this);
    continue_->setShortcut(Qt::Key_F7);
    continue_->setToolTip(tr("Continue the shown run where it stopped (F7)"));
    connect(start_, &QAction::triggered, this, &EvolutionPanel::startRun);
    connect(pause_, &QAction::toggled, this, [this](bool paused) {
        pause_->setText(paused ? tr("&Resume") : tr("&Pause"));
        if (paused) {
            session_.pauseLearning();
        } else {
            session_.resumeLearning();
        }
    });
    connect(stop_, &QAction::triggered, &session_, &StudioSession::stopLearning);
    connect(continue_, &QAction::triggered, this, [this] { session_.continueLearning(shownRun_); });

    chart_ = new FitnessChart;
    chart_->setObjectName(QStringLiteral("fitnessChart"));
    individuals_ = new ImageGrid(3, 3);
    individuals_->setObjectName(QStringLiteral("generationIndividuals"));
    individuals_->setPlaceholderText(tr("not started"));
    individuals_->setToolTip(
        tr("One sample each of the best, the median and the worst individual of the current "
           "generation, as the robot writes it"));
    currentBest_ = new ImageGrid(1, 1);
    currentBest_->setObjectName(QStringLiteral("currentBest"));
    currentBest_->setMinimumCellSide(112);
    currentBest_->setToolTip(tr("The best model so far, sampled afresh a few times a second"));
    stages_ = new ImageGrid(kLearningStages, kLearningStages);
    stages_->setObjectName(QStringLiteral("learningStages"));
    stages_->setMinimumCellSide(40);
    stages_->setToolTip(
        tr("The 15 learning stages (the paper's Fig. 7): the best model's stroke "
           "at every fifteenth of the run"));
    status_ = new QLabel;
    status_->setObjectName(QStringLiteral("evolutionStatus"));

    auto* controls = new QHBoxLayout;
    for (QAction* action : {start_, pause_, stop_, continue_}) {
        controls->addWidget(buttonFor(action));
    }
    controls->addStretch();

    auto* pictures = new QVBoxLayout;
    auto* individualsBox = new QGroupBox(tr("This generation"));
    (new QVBoxLayout(individualsBox))->addWidget(individuals_);
    auto* bestBox = new QGroupBox(tr("Best so far, resampled"));
    (new QVBoxLayout(bestBox))->addWidget(currentBest_);
    pictures->addWidget(individualsBox);
    pictures->addWidget(bestBox);
    pictures->addStretch();

    auto* middle = new QHBoxLayout;
    middle->addWidget(createSettingsForm());
    middle->addWidget(chart_, 1);
    middle->addLayout(pictures);

    auto* stagesBox = new QGroupBox(tr("Learning stages"));
    (new QVBoxLayout(stagesBox))->addWidget(stages_);

    auto* empty = new EmptyState(tr(
        "No learning run yet — train an evaluator in the Evaluator panel, then Start learning; or "
        "File ▸ Open run folder… to see and continue a --batch run."));
    const auto showEmpty = [this, empty] { empty->showWhile(session_.runs().empty()); };
    showEmpty();
    connect(&session_, &StudioSession::runsChanged, this, showEmpty);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(empty);
    layout->addLayout(controls);
    layout->addLayout(middle, 1);
    layout->addWidget(stagesBox);
    layout->addWidget(status_);
    setMinimumSize(720, 420);

    connect(&session_, &StudioSession::learningProgress, this, &EvolutionPanel::onProgress);
    // While a run learns, the best model so far is written afresh a few times a second even when
    // its generations take longer than that (the simulated writer, a big population).
    resampleTimer_ = new QTimer(this);
    resampleTimer_->setInterval(StudioSession::kResampleIntervalMs);
    connect(resampleTimer_, &QTimer::timeout, this, [this] {
        if (!resamplePending_ && sinceResample_.isValid() &&
            sinceResample_.elapsed() >= StudioSession::kResampleIntervalMs) {
            resamplePending_ = true;
            session_.resampleBest(shownRun_, ++resamples_);
        }
    });
    connect(&session_, &StudioSession::bestResampled, this,
            [this](int run, const GrayImage& image) {
                resamplePending_ = false;
                if (run == shownRun_ && !image.empty()) {
                    sinceResample_.restart();
                    const LearnState& state = session_.runs()[static_cast<std::size_t>(run)].state;
                    currentBest_->setCell(
                        0, toQImage(image),
                        tr("best %1").arg(state.population.bestEverFitness, 0, 'f', 3));
                }
            });
    connect(&session_, &StudioSession::learningStarted, this, [this](int run) {
        showRun(run);
        updateActions();
        sinceResample_.start();
        resampleTimer_->start();
    });
    connect(&session_, &StudioSession::learningNote, this, [this](int run, const QString& text) {
        if (run == shownRun_) {
            note_ = text;
            updateStatus(session_.runs()[static_cast<std::size_t>(run)].state);
        }
    });
    connect(&session_, &StudioSession::learningEnded, this, [this] {
        resampleTimer_->stop();
        pause_->setChecked(false);
        updateActions();
    });
    connect(&session_, &StudioSession::runsChanged, this, [this] {
        const int last = static_cast<int>(session_.runs().size()) - 1;
        // A run that just ended stays as it is (its last generation's strokes included).
        if (!session_.isLearning() && last != shownRun_) {
            showRun(last);
        }
        updateActions();
    });
    connect(&session_, &StudioSession::evaluatorsChanged, this, &EvolutionPanel::updateActions);
    connect(&session_, &StudioSession::projectOpened, this, [this] {
        setSettings(session_.learnSettings());
        showRun(static_cast<int>(session_.runs().size()) - 1);
        updateActions();
    });
    setSettings(session_.learnSettings());
    chart_->reset(generations_->value());
    updateActions();
}

QWidget* EvolutionPanel::createSettingsForm() {
    auto* box = new QGroupBox(tr("Settings"));
    auto* form = new QFormLayout(box);
    stroke_ = new QComboBox;
    stroke_->setObjectName(QStringLiteral("learnClass"));
    for (const StrokeClass stroke : learnableStrokeTypes(session_.dataset())) {
        stroke_->addItem(strokeClassLabel(stroke), static_cast<int>(stroke));
    }
    stroke_->setToolTip(tr("The stroke class or type to learn; it needs a trained evaluator"));
    points_ = settingSpinBox(settings::kPoints, tr("T: points of the trajectory (the paper: 6)"));
    population_ = settingSpinBox(settings::kPopulation, tr("Np: population size (the paper: 60)"));
    islands_ = settingSpinBox(
        settings::kIslands,
        tr("Islands: populations of Np learning side by side, the best of each migrating to the "
           "next every 10 generations (the paper: 1; each island adds Np models a generation)"));
    islands_->setObjectName(QStringLiteral("learnIslands"));
    generations_ = settingSpinBox(settings::kGenerations, tr("G: generations (the paper: 2000)"));
    samples_ = settingSpinBox(settings::kSamples,
                              tr("l: strokes sampled per model and generation (Eq. 14)"));
    seed_ =
        new SeedSpinBox(settings::kSeed, tr("The run's seed: the same seed gives the same run"));
    seed_->setObjectName(QStringLiteral("learnSeed"));
    F_ = settingDoubleSpinBox(settings::kF,
                              tr("F: the scale factor of the mutation, Eq. 7 (the paper: 0.9)"));
    Cr_ = settingDoubleSpinBox(settings::kCr, tr("Cr: the crossover rate, Eq. 8 (the paper: 0.6)"));
    writer_ = new QComboBox;
    writer_->addItem(tr("kinematic (fast)"), static_cast<int>(WriterKind::Kinematic));
    writer_->addItem(tr("simulated arm (Bullet)"), static_cast<int>(WriterKind::Simulated));
    writer_->setToolTip(
        tr("Who writes each sampled stroke: the exact kinematic brush, or the "
           "simulated arm photographed by the camera"));
    order_ = new QComboBox;
    order_->addItem(tr("as given"), static_cast<int>(PointOrder::AsGiven));
    order_->addItem(tr("sorted by x, y (the paper's)"), static_cast<int>(PointOrder::SortedXY));
    order_->setToolTip(tr("The order the arm visits the points in"));
    fitness_ = new QComboBox;
    fitness_->setObjectName(QStringLiteral("learnFitness"));
    fitness_->addItem(tr("class (classifier, true size, motion)"),
                      static_cast<int>(FitnessKind::Class));
    fitness_->addItem(tr("the paper's Eq. 14"), static_cast<int>(FitnessKind::Paper));
    fitness_->setToolTip(
        tr("What a model is rewarded for: the class fitness also asks the stroke-type classifier "
           "whether each sample is this class, and checks its true size and that it is written "
           "once, in the class's direction (it trains the classifier once, about 20 s); the "
           "paper's is the evaluator's score alone"));
    form->addRow(tr("Class"), stroke_);
    form->addRow(tr("Points T"), points_);
    form->addRow(tr("Population Np"), population_);
    form->addRow(tr("Islands"), islands_);
    form->addRow(tr("Generations G"), generations_);
    form->addRow(tr("F"), F_);
    form->addRow(tr("Cr"), Cr_);
    form->addRow(tr("Samples l"), samples_);
    form->addRow(tr("Seed"), seed_);
    form->addRow(tr("Writer"), writer_);
    form->addRow(tr("Point order"), order_);
    form->addRow(tr("Fitness"), fitness_);
    return box;
}

LearnSettings EvolutionPanel::settings() const {
    LearnSettings settings;
    settings.fitness = static_cast<FitnessKind>(fitness_->currentData().toInt());
    settings.stroke = static_cast<StrokeClass>(stroke_->currentData().toInt());
    settings.points = points_->value();
    settings.populationSize = population_->value();
    settings.islands = islands_->value();
    settings.migrationInterval = migrationInterval_;
    settings.generations = generations_->value();
    settings.F = F_->value();
    settings.Cr = Cr_->value();
    settings.samples = samples_->value();
    settings.seed = seed_->value();
    settings.writer = static_cast<WriterKind>(writer_->currentData().toInt());
    settings.order = static_cast<PointOrder>(order_->currentData().toInt());
    return settings;
}

void EvolutionPanel::setSettings(const LearnSettings& settings) {
    stroke_->setCurrentIndex(stroke_->findData(static_cast<int>(settings.stroke)));
    points_->setValue(settings.points);
    population_->setValue(settings.populationSize);
    islands_->setValue(settings.islands);
    migrationInterval_ = settings.migrationInterval;
    generations_->setValue(settings.generations);
    F_->setValue(settings.F);
    Cr_->setValue(settings.Cr);
    samples_->setValue(settings.samples);
    seed_->setValue(settings.seed);
    writer_->setCurrentIndex(writer_->findData(static_cast<int>(settings.writer)));
    order_->setCurrentIndex(order_->findData(static_cast<int>(settings.order)));
    fitness_->setCurrentIndex(fitness_->findData(static_cast<int>(settings.fitness)));
}

void EvolutionPanel::startRun() {
    session_.setLearnSettings(settings());
    session_.startLearning(settings());
}

void EvolutionPanel::showRun(int run) {
    shownRun_ = run;
    readout_ = StrokeReadout{};
    note_.clear();
    individuals_->clear();
    currentBest_->clear();
    if (run < 0) {
        chart_->reset(generations_->value());
        stages_->clear();
        status_->clear();
        return;
    }
    const LearnState& state = session_.runs()[static_cast<std::size_t>(run)].state;
    chart_->showHistory(state.history, state.settings.generations);
    showStages(state);
    if (!state.bestSamples.empty()) {
        currentBest_->setCell(0, toQImage(state.bestSamples.front()),
                              tr("best %1").arg(state.population.bestEverFitness, 0, 'f', 3));
    }
    updateStatus(state);
}

void EvolutionPanel::onProgress(const LearningSnapshot& snapshot) {
    if (snapshot.run != shownRun_) {
        showRun(snapshot.run);
    } else {
        chart_->append(snapshot.newLines);
    }
    const LearnState& state = snapshot.state;
    showStages(state);
    individuals_->setCell(0, snapshot.best.image.empty() ? QImage() : toQImage(snapshot.best.image),
                          fitnessCaption(tr("best"), snapshot.best));
    individuals_->setCell(
        1, snapshot.median.image.empty() ? QImage() : toQImage(snapshot.median.image),
        fitnessCaption(tr("median"), snapshot.median));
    individuals_->setCell(2,
                          snapshot.worst.image.empty() ? QImage() : toQImage(snapshot.worst.image),
                          fitnessCaption(tr("worst"), snapshot.worst));
    if (snapshot.bestReadout.count > 0) {
        readout_ = snapshot.bestReadout;
    }
    if (!snapshot.bestResample.empty()) {
        sinceResample_.restart();
        currentBest_->setCell(0, toQImage(snapshot.bestResample),
                              tr("best %1").arg(state.population.bestEverFitness, 0, 'f', 3));
    }
    updateStatus(state);
}

void EvolutionPanel::showStages(const LearnState& state) {
    if (stages_->filledCells() == static_cast<int>(state.stages.size())) {
        return;
    }
    for (int k = 0; k < kLearningStages; ++k) {
        if (k < static_cast<int>(state.stages.size())) {
            stages_->setCell(k, toQImage(state.stages[static_cast<std::size_t>(k)]),
                             QString::number(stageGeneration(k + 1, state.settings.generations)));
        } else {
            stages_->setCell(k, QImage(),
                             QString::number(stageGeneration(k + 1, state.settings.generations)));
        }
    }
}

void EvolutionPanel::updateStatus(const LearnState& state) {
    QString text;
    if (state.history.empty()) {
        text = tr("Run %1 · %2: starting")
                   .arg(shownRun_ + 1)
                   .arg(strokeClassHanzi(state.settings.stroke));
        if (!note_.isEmpty()) {
            text += QStringLiteral(" · ") + note_;
        }
    } else {
        const DeLogLine& last = state.history.back();
        //: %1 run number, %2 class, %3/%4 generation of G, %5 mean fitness, %6 best so far.
        text = tr("Run %1 · %2 · generation %3 of %4 · mean %5 · best %6")
                   .arg(shownRun_ + 1)
                   .arg(strokeClassHanzi(state.settings.stroke))
                   .arg(last.generation)
                   .arg(state.settings.generations)
                   .arg(last.mean, 0, 'f', 3)
                   .arg(last.best, 0, 'f', 3);
    }
    text += strokeReadoutText(readout_);
    if (session_.isLearning() && session_.activeRun() == shownRun_ && session_.isPaused()) {
        text += tr(" · paused");
    }
    status_->setText(text);
}

void EvolutionPanel::updateActions() {
    const bool learning = session_.isLearning();
    start_->setEnabled(!learning);
    pause_->setEnabled(learning);
    stop_->setEnabled(learning);
    const bool resumable = shownRun_ >= 0 && shownRun_ < static_cast<int>(session_.runs().size()) &&
                           !session_.runs()[static_cast<std::size_t>(shownRun_)].state.finished();
    continue_->setEnabled(!learning && resumable);
}

}  // namespace calligraphy::ui
