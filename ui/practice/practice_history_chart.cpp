// SPDX-License-Identifier: Apache-2.0
#include "practice/practice_history_chart.h"

#include <QPainter>
#include <algorithm>

namespace calligraphy::ui {

PracticeHistoryChart::PracticeHistoryChart(QWidget* parent) : QWidget(parent) {
    setObjectName(QStringLiteral("practiceHistory"));
}

void PracticeHistoryChart::showType(const std::vector<PracticeSession>& sessions,
                                    const std::string& type) {
    points_.clear();
    robot_.reset();
    for (const PracticeSession& session : sessions) {
        for (const PracticeAttempt& attempt : session.attempts) {
            if (attempt.type != type) {
                continue;
            }
            if (attempt.score) {
                points_.push_back({*attempt.score, attempt.accepted});
            }
            if (attempt.robotScore) {
                robot_ = attempt.robotScore;  // the latest: the evaluator of the moment
            }
        }
    }
    update();
}

void PracticeHistoryChart::paintEvent(QPaintEvent*) {
    QPainter painter(this);
    painter.setRenderHint(QPainter::Antialiasing);
    const QRectF frame = QRectF(rect()).adjusted(44, 16, -12, -28);
    painter.fillRect(rect(), palette().base());
    painter.setPen(palette().text().color());
    if (points_.empty()) {
        painter.drawText(rect(), Qt::AlignCenter | Qt::TextWordWrap,
                         tr("No scored attempts of this type yet."));
        return;
    }
    // The score axis spans the points and the robot's line, a little beyond.
    double low = points_.front().score, high = low;
    for (const Point& p : points_) {
        low = std::min(low, p.score);
        high = std::max(high, p.score);
    }
    if (robot_) {
        low = std::min(low, *robot_);
        high = std::max(high, *robot_);
    }
    const double pad = std::max(0.02, (high - low) * 0.1);
    low -= pad;
    high += pad;
    const int count = static_cast<int>(points_.size());
    const auto at = [&](int i, double score) {
        const double x =
            count == 1 ? frame.center().x() : frame.left() + frame.width() * i / (count - 1);
        return QPointF(x, frame.bottom() - (score - low) / (high - low) * frame.height());
    };
    painter.setPen(QPen(palette().mid().color(), 1));
    painter.drawRect(frame);
    painter.setPen(palette().text().color());
    const int line = fontMetrics().height();
    painter.drawText(QRectF(0, frame.top() - line / 2.0, 40, line),
                     Qt::AlignRight | Qt::AlignVCenter, QString::number(high, 'f', 2));
    painter.drawText(QRectF(0, frame.bottom() - line / 2.0, 40, line),
                     Qt::AlignRight | Qt::AlignVCenter, QString::number(low, 'f', 2));
    painter.drawText(QRectF(frame.left(), frame.bottom() + 4, frame.width(), 20), Qt::AlignCenter,
                     tr("attempts, oldest first (score, Eq. 10)"));
    if (robot_) {
        painter.setPen(QPen(QColor(205, 60, 45), 1.5, Qt::DashLine));
        const double y = at(0, *robot_).y();
        painter.drawLine(QPointF(frame.left(), y), QPointF(frame.right(), y));
        painter.drawText(QRectF(frame.left() + 4, y - line - 1, frame.width() - 8, line),
                         Qt::AlignRight | Qt::AlignBottom, tr("the robot"));
    }
    painter.setPen(QPen(QColor(30, 80, 160), 1.5));
    for (int i = 1; i < count; ++i) {
        painter.drawLine(at(i - 1, points_[static_cast<std::size_t>(i - 1)].score),
                         at(i, points_[static_cast<std::size_t>(i)].score));
    }
    for (int i = 0; i < count; ++i) {
        const Point& p = points_[static_cast<std::size_t>(i)];
        const QPointF c = at(i, p.score);
        if (p.accepted) {
            painter.setPen(Qt::NoPen);
            painter.setBrush(QColor(46, 125, 50));
            painter.drawEllipse(c, 4, 4);
        } else {
            painter.setPen(QPen(QColor(198, 40, 40), 2));
            painter.drawLine(c + QPointF(-4, -4), c + QPointF(4, 4));
            painter.drawLine(c + QPointF(-4, 4), c + QPointF(4, -4));
        }
    }
}

}  // namespace calligraphy::ui
