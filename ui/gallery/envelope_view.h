// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <QWidget>
#include <vector>

#include "learning/trajectory_model.h"
#include "trajectory/stroke_trajectory.h"

namespace calligraphy::ui {

/// The spread of a trajectory model drawn over its strokes: every sampled stroke's path (the
/// robot's Catmull-Rom spline through its points, thin), the model's mean path (thick, its
/// width following the pressure) and at each of its T points the 2σ ellipse of Eq. 13's
/// diagonal normal, in the stroke box (x right, y up the page).
class EnvelopeView : public QWidget {
    Q_OBJECT

  public:
    explicit EnvelopeView(QWidget* parent = nullptr);

    void setModel(const TrajectoryModel& model, PointOrder order,
                  const std::vector<StrokeTrajectory>& samples);
    void clear();
    bool hasModel() const { return !model_.mean.empty(); }

    QSize sizeHint() const override { return {260, 260}; }
    QSize minimumSizeHint() const override { return {160, 160}; }
    bool hasHeightForWidth() const override { return true; }
    int heightForWidth(int width) const override { return width; }

  protected:
    void paintEvent(QPaintEvent* event) override;

  private:
    TrajectoryModel model_;
    PointOrder order_ = PointOrder::AsGiven;
    std::vector<std::vector<TrajectoryPoint>> samplePaths_;  ///< dense, stroke frame
    std::vector<TrajectoryPoint> meanPath_;
};

}  // namespace calligraphy::ui
