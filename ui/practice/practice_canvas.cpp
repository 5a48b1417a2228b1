// SPDX-License-Identifier: Apache-2.0
#include "practice/practice_canvas.h"

#include <QMouseEvent>
#include <QPainter>
#include <QTabletEvent>
#include <QTimer>
#include <QTouchEvent>
#include <algorithm>
#include <cmath>
#include <exception>

#include "dataset/outline_painter_path.h"
#include "robot/writing_setup.h"

namespace calligraphy::ui {

namespace {

constexpr int kLiveInkMs = 40;  // the live ink's pace: 25 brush renders a second at most
constexpr int kHintFrameMs = 30;
constexpr int kHintFrames = 40;   // the robot's hint takes about 1.2 s to write
constexpr double kMinStep = 1.0;  // font units between reported points
constexpr double kMinExtent = 8;  // font units: a tap smaller than this is no stroke

// The sheet in font units: the em box (x 0–1024, y −124–900) widened by the margin, which is
// kSheetMarginMm of the stroke box's γ millimetres.
double marginUnits() {
    return kSheetMarginMm / defaultWritingSetup().mapping.gamma * 1024.0;
}
constexpr double kBoxLeft = 0, kBoxTop = 900, kBoxSide = 1024;

GrayImage maxOf(const GrayImage& a, const GrayImage& b) {
    if (a.empty()) {
        return b;
    }
    if (b.empty() || b.width != a.width || b.height != a.height) {
        return a;
    }
    GrayImage out = a;
    for (int y = 0; y < a.height; ++y) {
        for (int x = 0; x < a.width; ++x) {
            out.at(x, y) = std::max(a.at(x, y), b.at(x, y));
        }
    }
    return out;
}

}  // namespace

PracticeCanvas::PracticeCanvas(QWidget* parent) : PracticeGridView(parent) {
    setAttribute(Qt::WA_AcceptTouchEvents);
    setCursor(Qt::CrossCursor);
    setObjectName(QStringLiteral("practiceCanvas"));
    clock_.start();
    sinceInk_.start();
    inkTimer_ = new QTimer(this);
    inkTimer_->setSingleShot(true);
    connect(inkTimer_, &QTimer::timeout, this, [this] { renderStroke(true); });
    hintTimer_ = new QTimer(this);
    hintTimer_->setInterval(kHintFrameMs);
    connect(hintTimer_, &QTimer::timeout, this, &PracticeCanvas::advanceHint);
}

void PracticeCanvas::setHalfWidth(double units) {
    halfWidth_ = units > 0 ? units : halfWidth_;
}

void PracticeCanvas::setMousePressure(double pressure) {
    mousePressure_ = std::clamp(pressure, 0.0, 1.0);
}

void PracticeCanvas::setGuide(std::vector<QPainterPath> strokes, int highlighted) {
    guide_ = std::move(strokes);
    guideHighlighted_ = highlighted;
    update();
}

void PracticeCanvas::clearSheet() {
    inkTimer_->stop();
    writing_ = false;
    stroke_.clear();
    kept_ = GrayImage();
    current_ = GrayImage();
    clearHint();
    showInk();
}

void PracticeCanvas::keepLastStroke() {
    kept_ = maxOf(kept_, current_);
    current_ = GrayImage();
    showInk();
}

void PracticeCanvas::dropLastStroke() {
    current_ = GrayImage();
    showInk();
}

QPointF PracticeCanvas::toFontUnits(const QPointF& point) const {
    const QRectF sheet = sheetRect();
    const double m = marginUnits(), span = kBoxSide + 2 * m;
    return {kBoxLeft - m + (point.x() - sheet.left()) / sheet.width() * span,
            kBoxTop + m - (point.y() - sheet.top()) / sheet.height() * span};
}

QPointF PracticeCanvas::toWidget(double x, double y) const {
    const QRectF sheet = sheetRect();
    const double m = marginUnits(), span = kBoxSide + 2 * m;
    return {sheet.left() + (x - kBoxLeft + m) / span * sheet.width(),
            sheet.top() + (kBoxTop + m - y) / span * sheet.height()};
}

void PracticeCanvas::begin(const QPointF& position, double pressure, Input input) {
    if (!accepting_) {
        return;
    }
    inkTimer_->stop();
    writing_ = true;
    input_ = input;
    stroke_.clear();
    current_ = GrayImage();  // a rejected stroke still on the sheet goes with the next one
    emit strokeStarted();
    extend(position, pressure);
}

void PracticeCanvas::extend(const QPointF& position, double pressure) {
    if (!writing_) {
        return;
    }
    // Held to the sheet: a pen that leaves it writes along its edge.
    const QRectF sheet = sheetRect();
    const QPointF inside(std::clamp(position.x(), sheet.left(), sheet.right()),
                         std::clamp(position.y(), sheet.top(), sheet.bottom()));
    const QPointF font = toFontUnits(inside);
    const double time = static_cast<double>(clock_.nsecsElapsed()) / 1e9;
    grading::PenPoint point{font.x(), font.y(), std::clamp(pressure, 0.0, 1.0), time};
    if (!stroke_.empty()) {
        grading::PenPoint& previous = stroke_.back();
        if (std::hypot(point.x - previous.x, point.y - previous.y) < kMinStep) {
            previous.pressure = std::max(previous.pressure, point.pressure);
            return;
        }
        point.time = std::max(*point.time, *previous.time);
    }
    stroke_.push_back(point);
    renderStroke(false);
}

void PracticeCanvas::finish() {
    if (!writing_) {
        return;
    }
    writing_ = false;
    inkTimer_->stop();
    double minX = 1e9, maxX = -1e9, minY = 1e9, maxY = -1e9;
    for (const grading::PenPoint& p : stroke_) {
        minX = std::min(minX, p.x);
        maxX = std::max(maxX, p.x);
        minY = std::min(minY, p.y);
        maxY = std::max(maxY, p.y);
    }
    if (stroke_.size() < 2 || std::max(maxX - minX, maxY - minY) < kMinExtent) {
        stroke_.clear();
        current_ = GrayImage();
        showInk();
        return;  // a tap, not a stroke
    }
    renderStroke(true);
    last_ = stroke_;
    lastInk_ = current_;
    lastInput_ = input_;
    emit strokeWritten(last_);
}

GrayImage PracticeCanvas::inkOf(const grading::PenStroke& stroke) {
    if (stroke.size() < 2) {
        return {};
    }
    try {
        brush_.setTrajectory(
            grading::trajectoryOfPenStroke(stroke, halfWidth_, defaultWritingSetup()));
        return brush_.strokeBoxInk(brush_.steps() - 1, kSheetMarginMm);
    } catch (const std::exception&) {
        return {};  // not writable yet (all points at one place): nothing to show
    }
}

void PracticeCanvas::renderStroke(bool now) {
    if (!now && sinceInk_.elapsed() < kLiveInkMs) {
        if (!inkTimer_->isActive()) {
            inkTimer_->start(kLiveInkMs);
        }
        return;
    }
    sinceInk_.restart();
    current_ = inkOf(stroke_);
    showInk();
}

void PracticeCanvas::showInk() {
    inkLayer_ = inkLayer(maxOf(kept_, current_), QColor(20, 18, 16));
    update();
}

void PracticeCanvas::showHint(const grading::PenStroke& stroke, double halfWidthUnits) {
    clearHint();
    try {
        hint_.setTrajectory(
            grading::trajectoryOfPenStroke(stroke, halfWidthUnits, defaultWritingSetup()));
    } catch (const std::exception&) {
        return;  // a median the arm cannot write: no hint to show
    }
    hintStep_ = hint_.writeBegin();
    advanceHint();
    hintTimer_->start();
}

void PracticeCanvas::clearHint() {
    hintTimer_->stop();
    hint_.clear();
    hintLayer_ = QImage();
    update();
}

bool PracticeCanvas::hintPlaying() const {
    return hintTimer_->isActive();
}

void PracticeCanvas::advanceHint() {
    if (!hint_.hasMotion()) {
        hintTimer_->stop();
        return;
    }
    const std::size_t end = hint_.writeEnd();
    const std::size_t step = std::max<std::size_t>(1, (end - hint_.writeBegin()) / kHintFrames);
    hintStep_ = std::min(end, hintStep_ + step);
    hintLayer_ = inkLayer(hint_.strokeBoxInk(hintStep_, kSheetMarginMm), QColor(205, 60, 45));
    if (hintStep_ >= end) {
        hintTimer_->stop();
    }
    update();
}

void PracticeCanvas::paintEvent(QPaintEvent*) {
    QPainter painter(this);
    painter.setRenderHint(QPainter::Antialiasing);
    paintSheet(painter);
    if (!guide_.empty()) {
        // Box coordinates (x, 900 − y) onto the sheet.
        const QPointF origin = toWidget(kBoxLeft, kBoxTop);
        const QPointF far = toWidget(kBoxLeft + kBoxSide, kBoxTop - kBoxSide);
        QTransform box;
        box.translate(origin.x(), origin.y());
        box.scale((far.x() - origin.x()) / kBoxSide, (far.y() - origin.y()) / kBoxSide);
        painter.save();
        painter.setTransform(box, true);
        painter.setPen(Qt::NoPen);
        for (std::size_t i = 0; i < guide_.size(); ++i) {
            const bool lit = static_cast<int>(i) == guideHighlighted_;
            painter.setBrush(lit ? QColor(110, 110, 110, 110) : QColor(110, 110, 110, 60));
            painter.drawPath(guide_[i]);
        }
        painter.restore();
    }
    painter.setRenderHint(QPainter::SmoothPixmapTransform);
    if (!hintLayer_.isNull()) {
        painter.drawImage(sheetRect(), hintLayer_);
    }
    if (!inkLayer_.isNull()) {
        painter.drawImage(sheetRect(), inkLayer_);
    }
}

void PracticeCanvas::mousePressEvent(QMouseEvent* event) {
    // A tablet or a finger the application did not take arrives again as a mouse: once is enough.
    if (event->source() != Qt::MouseEventNotSynthesized || event->button() != Qt::LeftButton) {
        return;
    }
    begin(event->localPos(), mousePressure_, Input::Mouse);
}

void PracticeCanvas::mouseMoveEvent(QMouseEvent* event) {
    if (input_ == Input::Mouse && event->source() == Qt::MouseEventNotSynthesized) {
        extend(event->localPos(), mousePressure_);
    }
}

void PracticeCanvas::mouseReleaseEvent(QMouseEvent* event) {
    if (input_ == Input::Mouse && event->source() == Qt::MouseEventNotSynthesized &&
        event->button() == Qt::LeftButton) {
        extend(event->localPos(), mousePressure_);
        finish();
    }
}

void PracticeCanvas::tabletEvent(QTabletEvent* event) {
    // The pen's own pressure; tilt the brush model has no use for (the robot's brush is held
    // upright).
    switch (event->type()) {
        case QEvent::TabletPress:
            begin(event->posF(), event->pressure(), Input::Tablet);
            break;
        case QEvent::TabletMove:
            if (input_ == Input::Tablet) {
                extend(event->posF(), event->pressure());
            }
            break;
        case QEvent::TabletRelease:
            if (input_ == Input::Tablet) {
                finish();
            }
            break;
        default:
            break;
    }
    event->accept();
}

bool PracticeCanvas::event(QEvent* event) {
    switch (event->type()) {
        case QEvent::TouchBegin:
        case QEvent::TouchUpdate:
        case QEvent::TouchEnd: {
            auto* touch = static_cast<QTouchEvent*>(event);
            if (touch->touchPoints().isEmpty()) {
                break;
            }
            const QTouchEvent::TouchPoint& finger = touch->touchPoints().first();
            const bool pressureKnown =
                touch->device() != nullptr &&
                touch->device()->capabilities().testFlag(QTouchDevice::Pressure);
            const double pressure = pressureKnown ? finger.pressure() : mousePressure_;
            if (event->type() == QEvent::TouchBegin) {
                begin(finger.pos(), pressure, Input::Touch);
            } else if (input_ == Input::Touch) {
                extend(finger.pos(), pressure);
                if (event->type() == QEvent::TouchEnd) {
                    finish();
                }
            }
            event->accept();
            return true;
        }
        default:
            break;
    }
    return PracticeGridView::event(event);
}

}  // namespace calligraphy::ui
