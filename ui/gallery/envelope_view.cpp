// SPDX-License-Identifier: Apache-2.0
#include "gallery/envelope_view.h"

#include <QPainter>
#include <QPainterPath>
#include <algorithm>
#include <exception>

#include "trajectory/smooth_path.h"

namespace calligraphy::ui {

namespace {

// The path the robot follows, densely sampled (empty for an unwritable trajectory).
std::vector<TrajectoryPoint> densePath(const StrokeTrajectory& trajectory) {
    try {
        validateTrajectory(trajectory);
        const SmoothPath path(orderedPoints(trajectory));
        std::vector<TrajectoryPoint> points;
        constexpr int kSteps = 80;
        for (int i = 0; i <= kSteps; ++i) {
            points.push_back(path.at(path.length() * i / kSteps));
        }
        return points;
    } catch (const std::exception&) {
        return {};
    }
}

}  // namespace

EnvelopeView::EnvelopeView(QWidget* parent) : QWidget(parent) {
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Preferred);
}

void EnvelopeView::setModel(const TrajectoryModel& model, PointOrder order,
                            const std::vector<StrokeTrajectory>& samples) {
    model_ = model;
    order_ = order;
    samplePaths_.clear();
    for (const StrokeTrajectory& sample : samples) {
        samplePaths_.push_back(densePath(sample));
    }
    meanPath_ = densePath({model.mean, order});
    update();
}

void EnvelopeView::clear() {
    model_ = {};
    samplePaths_.clear();
    meanPath_.clear();
    update();
}

void EnvelopeView::paintEvent(QPaintEvent*) {
    QPainter painter(this);
    painter.setRenderHint(QPainter::Antialiasing);
    const int side = std::min(width(), height()) - 8;
    const QRectF box((width() - side) / 2.0, (height() - side) / 2.0, side, side);
    painter.fillRect(box, QColor(250, 248, 240));
    painter.setPen(QPen(QColor(200, 190, 170), 1, Qt::DashLine));
    painter.drawRect(box);
    if (model_.mean.empty()) {
        painter.setPen(palette().placeholderText().color());
        painter.drawText(box, Qt::AlignCenter, tr("no model"));
        return;
    }
    // Stroke frame → widget: y up the page.
    const auto map = [&](double x, double y) {
        return QPointF(box.left() + x * box.width(), box.bottom() - y * box.height());
    };
    painter.setPen(QPen(QColor(120, 120, 140, 90), 1));
    for (const auto& path : samplePaths_) {
        for (std::size_t i = 1; i < path.size(); ++i) {
            painter.drawLine(map(path[i - 1].x, path[i - 1].y), map(path[i].x, path[i].y));
        }
    }
    painter.setPen(Qt::NoPen);
    painter.setBrush(QColor(200, 60, 40, 60));
    for (std::size_t t = 0; t < model_.mean.size(); ++t) {
        const TrajectoryPoint& mean = model_.mean[t];
        const TrajectoryPoint& spread = model_.spread[t];
        painter.drawEllipse(map(mean.x, mean.y), 2 * spread.x * box.width() + 1.5,
                            2 * spread.y * box.height() + 1.5);
    }
    for (std::size_t i = 1; i < meanPath_.size(); ++i) {
        const double width = 1.0 + meanPath_[i].pressure * 1.6;
        painter.setPen(QPen(QColor(20, 20, 20), width, Qt::SolidLine, Qt::RoundCap));
        painter.drawLine(map(meanPath_[i - 1].x, meanPath_[i - 1].y),
                         map(meanPath_[i].x, meanPath_[i].y));
    }
    painter.setPen(QPen(QColor(200, 60, 40), 1));
    painter.setBrush(QColor(200, 60, 40));
    for (std::size_t t = 0; t < model_.mean.size(); ++t) {
        painter.drawEllipse(map(model_.mean[t].x, model_.mean[t].y), 2.5, 2.5);
    }
}

}  // namespace calligraphy::ui
