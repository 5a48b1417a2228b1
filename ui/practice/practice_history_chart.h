// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <QWidget>
#include <optional>
#include <vector>

#include "learning/practice_log.h"

namespace calligraphy::ui {

/// A stroke type's practice history: the Eq. 10 score of every attempt at the type in the
/// practice log, in order (accepted ones as green dots, rejected as red crosses), and the
/// robot's own score of the type as a dashed line — is the student getting closer? Drawn with
/// QPainter: a few dozen points need no chart library.
class PracticeHistoryChart : public QWidget {
    Q_OBJECT

  public:
    explicit PracticeHistoryChart(QWidget* parent = nullptr);

    /// The attempts at type `type` (its id) across every sitting of `sessions`.
    void showType(const std::vector<PracticeSession>& sessions, const std::string& type);
    /// How many scored attempts it shows.
    int pointCount() const { return static_cast<int>(points_.size()); }

    QSize sizeHint() const override { return {360, 180}; }
    QSize minimumSizeHint() const override { return {200, 120}; }

  protected:
    void paintEvent(QPaintEvent* event) override;

  private:
    struct Point {
        double score = 0;
        bool accepted = false;
    };
    std::vector<Point> points_;
    std::optional<double> robot_;
};

}  // namespace calligraphy::ui
