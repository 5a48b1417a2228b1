// SPDX-License-Identifier: Apache-2.0
#include "dataset/character_view.h"

#include <QPainter>
#include <algorithm>

#include "dataset/outline_painter_path.h"

namespace calligraphy::ui {

namespace {

const QColor kPaper(0xfb, 0xf8, 0xf1);
const QColor kGridLine(0xe8, 0xb4, 0xa8);
const QColor kOtherStroke(0xa8, 0xa8, 0xa8);
const QColor kVermilion(0xe3, 0x42, 0x34);
constexpr int kMarginPixels = 8;

}  // namespace

CharacterView::CharacterView(QWidget* parent) : QWidget(parent) {
    QSizePolicy policy(QSizePolicy::Expanding, QSizePolicy::Preferred);
    policy.setHeightForWidth(true);
    setSizePolicy(policy);
}

void CharacterView::setCharacter(const CharacterRecord& character, int highlighted) {
    strokes_.clear();
    for (const StrokeRecord& stroke : character.strokes) {
        strokes_.push_back(toPainterPath(stroke.outline));
    }
    highlighted_ =
        highlighted >= 0 && highlighted < static_cast<int>(strokes_.size()) ? highlighted : -1;
    median_ = QPainterPath();
    if (highlighted_ >= 0) {
        const Polyline& median = character.strokes[static_cast<std::size_t>(highlighted_)].median;
        for (std::size_t i = 0; i < median.size(); ++i) {
            if (i == 0) {
                median_.moveTo(toBoxPoint(median[i]));
            } else {
                median_.lineTo(toBoxPoint(median[i]));
            }
        }
    }
    update();
}

void CharacterView::clear() {
    strokes_.clear();
    median_ = QPainterPath();
    highlighted_ = -1;
    update();
}

QSize CharacterView::sizeHint() const {
    return {280, 280};
}

QSize CharacterView::minimumSizeHint() const {
    return {120, 120};
}

void CharacterView::paintEvent(QPaintEvent* /*event*/) {
    QPainter painter(this);
    painter.setRenderHint(QPainter::Antialiasing);
    const int side = std::max(1, std::min(width(), height()));
    QRect square(0, 0, side, side);
    square.moveCenter(rect().center());
    painter.fillRect(square, kPaper);

    // From here on, draw in character-box units: the box fills the square less a margin.
    const double scale = (side - 2.0 * kMarginPixels) / kCharacterBoxSize;
    painter.translate(square.left() + kMarginPixels, square.top() + kMarginPixels);
    painter.scale(scale, scale);
    paintGrid(painter);

    painter.setPen(Qt::NoPen);
    for (std::size_t i = 0; i < strokes_.size(); ++i) {
        if (static_cast<int>(i) != highlighted_) {
            painter.fillPath(strokes_[i], kOtherStroke);
        }
    }
    if (highlighted_ < 0) {
        return;
    }
    painter.fillPath(strokes_[static_cast<std::size_t>(highlighted_)], kVermilion);
    // Cosmetic pens keep the median a constant width in pixels whatever the scale.
    QPen medianPen(QColor(255, 255, 255, 200), 1.5);
    medianPen.setCosmetic(true);
    medianPen.setStyle(Qt::DashLine);
    painter.strokePath(median_, medianPen);
    if (median_.elementCount() > 0) {
        const QPointF start = median_.elementAt(0);
        const double radius = 4.0 / scale;
        painter.setBrush(Qt::white);
        painter.drawEllipse(start, radius, radius);
    }
}

void CharacterView::paintGrid(QPainter& painter) const {
    QPen pen(kGridLine, 1.0);
    pen.setCosmetic(true);
    painter.setPen(pen);
    painter.setBrush(Qt::NoBrush);
    const double s = kCharacterBoxSize;
    painter.drawRect(QRectF(0, 0, s, s));
    pen.setStyle(Qt::DashLine);
    painter.setPen(pen);
    painter.drawLine(QPointF(s / 2, 0), QPointF(s / 2, s));
    painter.drawLine(QPointF(0, s / 2), QPointF(s, s / 2));
    painter.drawLine(QPointF(0, 0), QPointF(s, s));
    painter.drawLine(QPointF(s, 0), QPointF(0, s));
}

}  // namespace calligraphy::ui
