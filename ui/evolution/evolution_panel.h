// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <QElapsedTimer>
#include <QWidget>

#include "learning/stroke_learner.h"
#include "session/session_results.h"

class QAction;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSpinBox;
class QTimer;

namespace calligraphy::ui {

class FitnessChart;
class ImageGrid;
class SeedSpinBox;
class StudioSession;

/// Learning a stroke (Algorithm 1), watched live: the settings with the paper's values as
/// defaults, start / pause / resume / stop / continue, the Fig. 8 fitness chart, the Fig. 7
/// strip of 15 stages filling in, the best, median and worst individual of the current
/// generation as written strokes, and the best model so far resampled a few times a second.
class EvolutionPanel : public QWidget {
    Q_OBJECT

  public:
    explicit EvolutionPanel(StudioSession& session, QWidget* parent = nullptr);

    /// The settings as the form shows them.
    LearnSettings settings() const;
    void setSettings(const LearnSettings& settings);

    QAction* startAction() const { return start_; }
    QAction* pauseAction() const { return pause_; }
    QAction* stopAction() const { return stop_; }
    QAction* continueAction() const { return continue_; }

    FitnessChart* chart() const { return chart_; }
    ImageGrid* stages() const { return stages_; }
    ImageGrid* individuals() const { return individuals_; }
    ImageGrid* currentBest() const { return currentBest_; }
    /// The run the chart shows (−1: none).
    int shownRun() const { return shownRun_; }

  private:
    QWidget* createSettingsForm();
    void startRun();
    void showRun(int run);
    void onProgress(const LearningSnapshot& snapshot);
    void showStages(const LearnState& state);
    void updateActions();
    void updateStatus(const LearnState& state);

    StudioSession& session_;
    QComboBox* stroke_ = nullptr;
    QSpinBox* points_ = nullptr;
    QSpinBox* population_ = nullptr;
    QSpinBox* islands_ = nullptr;
    /// Not on the panel (10 generations unless a project's settings say otherwise): kept from
    /// setSettings so that a project's interval survives the panel.
    int migrationInterval_ = static_cast<int>(settings::kMigrationInterval.integerDefault);
    QSpinBox* generations_ = nullptr;
    QDoubleSpinBox* F_ = nullptr;
    QDoubleSpinBox* Cr_ = nullptr;
    QSpinBox* samples_ = nullptr;
    SeedSpinBox* seed_ = nullptr;
    QComboBox* writer_ = nullptr;
    QComboBox* order_ = nullptr;
    QComboBox* fitness_ = nullptr;
    StrokeReadout readout_;  ///< the classifier's latest reading of the shown run's best model
    QString note_;           ///< what the shown run does before its first generation
    QAction* start_ = nullptr;
    QAction* pause_ = nullptr;
    QAction* stop_ = nullptr;
    QAction* continue_ = nullptr;
    FitnessChart* chart_ = nullptr;
    ImageGrid* stages_ = nullptr;
    ImageGrid* individuals_ = nullptr;
    ImageGrid* currentBest_ = nullptr;
    QLabel* status_ = nullptr;
    QTimer* resampleTimer_ = nullptr;  ///< keeps "best so far" fresh between slow generations
    QElapsedTimer sinceResample_;
    bool resamplePending_ = false;
    std::uint64_t resamples_ = 0;
    int shownRun_ = -1;
};

}  // namespace calligraphy::ui
