// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <QElapsedTimer>
#include <QImage>
#include <QPainterPath>
#include <vector>

#include "grading/pen_stroke.h"
#include "session/writing_playback.h"
#include "teaching/practice_grid_view.h"

class QTimer;

namespace calligraphy::ui {

/// The practice sheet a student writes on: a mouse, a finger or a pen tablet (with the pen's
/// pressure; a mouse and a finger without one write at mousePressure(), which the student sets).
/// The ink appears as the pen moves, laid down by the robot's own brush model: each stroke is
/// turned into the trajectory the grader writes (grading/pen_stroke.h, trajectoryOfPenStroke)
/// and stamped as the arm stamps its ink (WritingPlayback), so the student's strokes and the
/// robot's look alike and what the student sees is what is graded.
///
/// The sheet is the stroke box (the character's 1024-unit em box) with kSheetMarginMm of paper
/// round it; points are reported in font units (y up). A faint guide of the character can be
/// drawn under the ink, and a hint: the robot writing one stroke, in vermilion, animated.
class PracticeCanvas : public PracticeGridView {
    Q_OBJECT

  public:
    enum class Input { None, Mouse, Tablet, Touch };

    explicit PracticeCanvas(QWidget* parent = nullptr);

    /// The target stroke's mean half-width (font units, grading::meanHalfWidth): the pressure
    /// mapping the grader uses, so the ink is as wide as the graded stroke.
    void setHalfWidth(double units);
    /// The pressure of a mouse or a finger, in [0, 1].
    void setMousePressure(double pressure);
    double mousePressure() const { return mousePressure_; }

    /// Faint outlines under the ink (box coordinates, dataset/outline_painter_path.h); the
    /// `highlighted` one (or none, −1) a little darker.
    void setGuide(std::vector<QPainterPath> strokes, int highlighted);
    /// Removes all ink, the hint and any stroke being written.
    void clearSheet();
    /// The last written stroke stays on the sheet (accepted), or is taken off it (rejected).
    void keepLastStroke();
    void dropLastStroke();

    /// The robot writes `stroke` (font units) with the brush as a hint, over about a second.
    void showHint(const grading::PenStroke& stroke, double halfWidthUnits);
    void clearHint();
    bool hasHint() const { return !hintLayer_.isNull(); }
    bool hintPlaying() const;

    /// The last stroke written (pen up), as reported, and its ink over the sheet (1 = ink).
    const grading::PenStroke& lastStroke() const { return last_; }
    const GrayImage& lastInk() const { return lastInk_; }
    Input lastInput() const { return lastInput_; }
    bool isWriting() const { return writing_; }
    /// While false (a stroke is being graded) the sheet takes no new stroke.
    void setAcceptingInput(bool accepting) { accepting_ = accepting; }
    bool acceptingInput() const { return accepting_; }

    /// Widget pixels ↔ font units.
    QPointF toFontUnits(const QPointF& widgetPoint) const;
    QPointF toWidget(double x, double y) const;

  signals:
    void strokeStarted();
    /// Pen up after a stroke (a tap that did not move is not one).
    void strokeWritten(const calligraphy::grading::PenStroke& stroke);

  protected:
    void paintEvent(QPaintEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void tabletEvent(QTabletEvent* event) override;
    bool event(QEvent* event) override;

  private:
    void begin(const QPointF& position, double pressure, Input input);
    void extend(const QPointF& position, double pressure);
    void finish();
    /// Writes the stroke so far with the brush; at most every kLiveInkMs while it is written.
    void renderStroke(bool now);
    GrayImage inkOf(const grading::PenStroke& stroke);
    void showInk();
    void advanceHint();

    double halfWidth_ = 32;
    double mousePressure_ = 0.5;
    std::vector<QPainterPath> guide_;
    int guideHighlighted_ = -1;
    GrayImage kept_;     ///< the accepted strokes' ink
    GrayImage current_;  ///< the stroke being written (or the last one, until kept or dropped)
    QImage inkLayer_, hintLayer_;
    grading::PenStroke stroke_, last_;
    GrayImage lastInk_;
    Input input_ = Input::None, lastInput_ = Input::None;
    bool writing_ = false;
    bool accepting_ = true;
    WritingPlayback brush_, hint_;
    std::size_t hintStep_ = 0;
    QTimer* hintTimer_ = nullptr;
    QTimer* inkTimer_ = nullptr;
    QElapsedTimer clock_, sinceInk_;
};

}  // namespace calligraphy::ui
