// SPDX-License-Identifier: Apache-2.0
#include "arm/arm_panel.h"

#include <QAction>
#include <QComboBox>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSlider>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>
#include <exception>

#include "arm/arm_view.h"
#include "dataset/display_names.h"
#include "dataset/gray_image_conversion.h"
#include "learning/trajectory_model.h"
#include "session/studio_session.h"
#include "widgets/run_selector.h"

namespace calligraphy::ui {

namespace {
constexpr int kFrameMs = 16;        // ~60 frames a second while playing
constexpr int kPhotoEveryMs = 150;  // the camera's view, a few times a second while playing
constexpr int kCameraWidth = 384;
}  // namespace

ArmPanel::ArmPanel(StudioSession& session, QWidget* parent) : QWidget(parent), session_(session) {
    play_ = new QAction(tr("&Play"), this);
    play_->setCheckable(true);
    play_->setShortcut(QKeySequence(Qt::CTRL + Qt::Key_Space));
    play_->setToolTip(tr("Play or pause the arm writing the stroke (Ctrl+Space)"));
    connect(play_, &QAction::toggled, this, &ArmPanel::setPlaying);

    run_ = new QComboBox;
    run_->setObjectName(QStringLiteral("armRun"));
    run_->setToolTip(
        tr("The learning run whose learned stroke (its best model's means) is written"));
    connect(run_, QOverload<int>::of(&QComboBox::activated), this,
            [this] { showRun(run_->currentData().toInt()); });
    speed_ = new QComboBox;
    speed_->setObjectName(QStringLiteral("armSpeed"));
    for (const double speed : {0.1, 0.25, 0.5, 1.0, 2.0}) {
        //: Playback speed, e.g. "0.25×".
        speed_->addItem(tr("%1×").arg(speed), speed);
    }
    speed_->setCurrentIndex(2);
    speed_->setToolTip(tr("Playback speed (1× is the arm's real speed)"));
    scrubber_ = new QSlider(Qt::Horizontal);
    scrubber_->setObjectName(QStringLiteral("armScrubber"));
    scrubber_->setToolTip(tr("Drag to any moment of the writing"));
    connect(scrubber_, &QSlider::valueChanged, this, [this](int value) {
        if (value != step_) {
            seek(value);
        }
    });
    time_ = new QLabel;
    time_->setObjectName(QStringLiteral("armTime"));
    camera_ = new QLabel;
    camera_->setObjectName(QStringLiteral("armCamera"));
    camera_->setFixedSize(kCameraWidth, kCameraWidth * 3 / 4);
    camera_->setAlignment(Qt::AlignCenter);
    camera_->setToolTip(
        tr("What the camera above the board sees (the image the simulated writer "
           "rectifies and scores)"));

    auto* playButton = new QToolButton;
    playButton->setDefaultAction(play_);
    auto* controls = new QHBoxLayout;
    controls->addWidget(new QLabel(tr("Run")));
    controls->addWidget(run_, 1);
    controls->addWidget(playButton);
    controls->addWidget(scrubber_, 2);
    controls->addWidget(time_);
    controls->addWidget(new QLabel(tr("Speed")));
    controls->addWidget(speed_);

    auto* cameraBox = new QGroupBox(tr("The camera's view"));
    auto* cameraLayout = new QVBoxLayout(cameraBox);
    cameraLayout->addWidget(camera_);
    cameraLayout->addStretch();
    body_ = new QHBoxLayout;
    body_->addWidget(cameraBox);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(controls);
    layout->addLayout(body_, 1);
    setMinimumSize(720, 360);

    timer_ = new QTimer(this);
    timer_->setInterval(kFrameMs);
    connect(timer_, &QTimer::timeout, this, &ArmPanel::advance);
    connect(&session_, &StudioSession::runsChanged, this, &ArmPanel::refreshRuns);
    connect(&session_, &StudioSession::learningEnded, this, [this](int run) { showRun(run); });
    connect(&session_, &StudioSession::projectOpened, this,
            [this] { showRun(static_cast<int>(session_.runs().size()) - 1); });
    refreshRuns();
    showStep(true);
}

void ArmPanel::showEvent(QShowEvent* event) {
    QWidget::showEvent(event);
    // A QOpenGLWidget turns its whole window to OpenGL composition: it is made only once the
    // panel is really on screen — checked after the event loop turns, since laying out the
    // tabbed docks shows and hides panels in passing.
    QTimer::singleShot(0, this, [this] {
        if (view_ != nullptr || noViewReason_ != nullptr || !isVisible()) {
            return;
        }
        if (!ArmView::openGlAvailable()) {
            noViewReason_ = new QLabel(
                tr("No OpenGL 3.3 context can be made on this display, so the 3D view is not "
                   "shown; the camera's view beside it still follows the writing."));
            noViewReason_->setWordWrap(true);
            noViewReason_->setAlignment(Qt::AlignCenter);
            body_->insertWidget(0, noViewReason_, 1);
            return;
        }
        view_ = new ArmView;
        view_->setObjectName(QStringLiteral("armView"));
        body_->insertWidget(0, view_, 1);
        view_->setScene(playback_.scene(static_cast<std::size_t>(step_)));
    });
}

void ArmPanel::refreshRuns() {
    fillRunSelector(*run_, session_, strokeClassLabel);
    play_->setEnabled(playback_.hasMotion());
}

void ArmPanel::showRun(int run) {
    refreshRuns();
    const int index = run_->findData(run);
    if (index < 0) {
        return;
    }
    run_->setCurrentIndex(index);
    const LearnState& state = session_.runs()[static_cast<std::size_t>(run)].state;
    try {
        const TrajectoryModel model = bestModel(state);
        playback_.setTrajectory({model.mean, state.settings.order});
    } catch (const std::exception& error) {
        playback_.clear();
        session_.reportFailure(tr("Planning the arm's motion"), QString::fromUtf8(error.what()));
    }
    scrubber_->setRange(0, std::max(0, steps() - 1));
    play_->setEnabled(playback_.hasMotion());
    seek(0);
}

void ArmPanel::showMotion(const WritingSetup& setup, const WritingMotion& motion,
                          const QString& label) {
    play_->setChecked(false);
    playback_.setMotion(setup, motion);
    {
        const QSignalBlocker blocker(run_);
        run_->setCurrentIndex(-1);
        run_->setPlaceholderText(label);
    }
    scrubber_->setRange(0, std::max(0, steps() - 1));
    play_->setEnabled(playback_.hasMotion());
    seek(0);
}

void ArmPanel::seek(int step) {
    step_ = std::clamp(step, 0, std::max(0, steps() - 1));
    position_ = step_;
    showStep(true);
}

void ArmPanel::setPlaying(bool playing) {
    play_->setText(playing ? tr("&Pause") : tr("&Play"));
    if (playing && playback_.hasMotion()) {
        if (step_ >= steps() - 1) {
            seek(0);  // from the start again
        }
        clock_.start();
        sincePhoto_.start();
        timer_->start();
    } else {
        timer_->stop();
        showStep(true);
    }
}

void ArmPanel::advance() {
    const double seconds = clock_.restart() / 1000.0;
    position_ += seconds * speed_->currentData().toDouble() / playback_.timeStep();
    step_ = std::min(static_cast<int>(position_), steps() - 1);
    const bool photo = sincePhoto_.elapsed() >= kPhotoEveryMs || step_ >= steps() - 1;
    if (photo) {
        sincePhoto_.restart();
    }
    showStep(photo);
    if (step_ >= steps() - 1) {
        play_->setChecked(false);
    }
}

void ArmPanel::showStep(bool updatePhoto) {
    if (view_ != nullptr) {
        view_->setScene(playback_.scene(static_cast<std::size_t>(step_)));
    }
    {
        const QSignalBlocker blocker(scrubber_);
        scrubber_->setValue(step_);
    }
    const double total = playback_.steps() * playback_.timeStep();
    //: Time in the writing motion: %1 now, %2 its duration, in seconds.
    time_->setText(
        tr("%1 / %2 s").arg(step_ * playback_.timeStep(), 0, 'f', 2).arg(total, 0, 'f', 2));
    if (updatePhoto) {
        const QImage photo = toQImage(playback_.cameraPhoto(static_cast<std::size_t>(step_)));
        camera_->setPixmap(QPixmap::fromImage(
            photo.scaled(camera_->size(), Qt::KeepAspectRatio, Qt::SmoothTransformation)));
    }
}

}  // namespace calligraphy::ui
