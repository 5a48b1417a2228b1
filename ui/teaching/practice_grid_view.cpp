// SPDX-License-Identifier: Apache-2.0
#include "teaching/practice_grid_view.h"

#include <QPainter>
#include <algorithm>

namespace calligraphy::ui {

PracticeGridView::PracticeGridView(QWidget* parent) : QWidget(parent) {
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
}

void PracticeGridView::setGrid(Grid grid) {
    grid_ = grid;
    update();
}

QImage PracticeGridView::inkLayer(const GrayImage& ink, QColor colour) {
    if (ink.empty()) {
        return {};
    }
    QImage layer(ink.width, ink.height, QImage::Format_ARGB32_Premultiplied);
    for (int y = 0; y < ink.height; ++y) {
        auto* row = reinterpret_cast<QRgb*>(layer.scanLine(y));
        for (int x = 0; x < ink.width; ++x) {
            const int alpha = std::clamp(static_cast<int>(ink.at(x, y) * 255.0f + 0.5f), 0, 255);
            row[x] = qPremultiply(qRgba(colour.red(), colour.green(), colour.blue(), alpha));
        }
    }
    return layer;
}

void PracticeGridView::setInk(const GrayImage& ink) {
    ink_ = inkLayer(ink, QColor(20, 18, 16));
    update();
}

QRectF PracticeGridView::sheetRect() const {
    const int side = std::min(width(), height()) - 16;
    return {(width() - side) / 2.0, (height() - side) / 2.0, static_cast<double>(side),
            static_cast<double>(side)};
}

void PracticeGridView::paintSheet(QPainter& painter) const {
    const QRectF box = sheetRect();
    painter.fillRect(box, QColor(252, 248, 236));
    const QColor red(205, 60, 45);
    painter.setPen(QPen(red, 3));
    painter.drawRect(box);
    painter.setPen(QPen(red, 1.5, Qt::DashLine));
    painter.drawLine(QPointF(box.center().x(), box.top()), QPointF(box.center().x(), box.bottom()));
    painter.drawLine(QPointF(box.left(), box.center().y()), QPointF(box.right(), box.center().y()));
    if (grid_ == Grid::Mi) {
        painter.drawLine(box.topLeft(), box.bottomRight());
        painter.drawLine(box.topRight(), box.bottomLeft());
    }
}

void PracticeGridView::paintEvent(QPaintEvent*) {
    QPainter painter(this);
    painter.setRenderHint(QPainter::Antialiasing);
    paintSheet(painter);
    if (!ink_.isNull()) {
        painter.setRenderHint(QPainter::SmoothPixmapTransform);
        painter.drawImage(sheetRect(), ink_);
    }
}

}  // namespace calligraphy::ui
