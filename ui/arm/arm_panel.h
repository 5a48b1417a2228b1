// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <QElapsedTimer>
#include <QWidget>

#include "session/writing_playback.h"

class QAction;
class QComboBox;
class QHBoxLayout;
class QLabel;
class QSlider;
class QTimer;

namespace calligraphy::ui {

class ArmView;
class StudioSession;

/// The arm writing a learned stroke in 3D (the paper's Fig. 3 / Fig. 9): the mean trajectory of
/// a run's best model, played, paused, scrubbed and sped up or slowed down, with the ink
/// appearing on the board as the brush moves, and beside it what the camera above the board
/// sees at that moment.
class ArmPanel : public QWidget {
    Q_OBJECT

  public:
    explicit ArmPanel(StudioSession& session, QWidget* parent = nullptr);

    QAction* playAction() const { return play_; }
    /// The 3D view; made when the panel is first shown (null before), so that a studio whose
    /// 3D arm panel stays hidden never needs an OpenGL context.
    ArmView* view() const { return view_; }
    QSlider* scrubber() const { return scrubber_; }
    QLabel* cameraView() const { return camera_; }
    /// Shows run `run`'s learned stroke (its best model's means), at its start.
    void showRun(int run);
    /// Shows a motion planned elsewhere (a whole character, from the Characters panel), at its
    /// start; `label` names it in the run selector's place.
    void showMotion(const WritingSetup& setup, const WritingMotion& motion, const QString& label);
    /// Moves to time step `step` of the motion (what the scrubber does).
    void seek(int step);
    int currentStep() const { return step_; }
    int steps() const { return static_cast<int>(playback_.steps()); }
    const WritingPlayback& playback() const { return playback_; }

  protected:
    void showEvent(QShowEvent* event) override;

  private:
    void refreshRuns();
    void advance();
    void showStep(bool updatePhoto);
    void setPlaying(bool playing);

    StudioSession& session_;
    WritingPlayback playback_;
    QComboBox* run_ = nullptr;
    QComboBox* speed_ = nullptr;
    QAction* play_ = nullptr;
    QSlider* scrubber_ = nullptr;
    QLabel* time_ = nullptr;
    ArmView* view_ = nullptr;
    QLabel* noViewReason_ = nullptr;  ///< in the view's place when there is no OpenGL
    QHBoxLayout* body_ = nullptr;
    QLabel* camera_ = nullptr;
    QTimer* timer_ = nullptr;
    QElapsedTimer clock_;
    QElapsedTimer sincePhoto_;
    int step_ = 0;
    double position_ = 0;  ///< in steps, fractional while playing slowly
};

}  // namespace calligraphy::ui
