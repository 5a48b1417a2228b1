// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <QtCharts/QChartView>
#include <vector>

#include "learning/differential_evolution.h"

namespace QtCharts {
class QAreaSeries;
class QLineSeries;
class QValueAxis;
}  // namespace QtCharts

namespace calligraphy::ui {

/// The paper's Fig. 8 live: each generation's mean fitness with its min–max band, and the best
/// fitness so far. Generations are appended as they arrive (the series are never rebuilt while
/// a run goes on), so the chart stays smooth however fast the learner runs.
class FitnessChart : public QtCharts::QChartView {
    Q_OBJECT

  public:
    explicit FitnessChart(QWidget* parent = nullptr);

    /// Empties the chart for a run of `generations` generations.
    void reset(int generations);
    /// Shows a run's whole history at once (a run chosen, a project opened).
    void showHistory(const std::vector<DeLogLine>& history, int generations);
    void append(const std::vector<DeLogLine>& lines);

    int pointCount() const;
    QtCharts::QLineSeries* meanSeries() const { return mean_; }
    QtCharts::QLineSeries* bestSeries() const { return best_; }

  private:
    QtCharts::QLineSeries* mean_;
    QtCharts::QLineSeries* best_;
    QtCharts::QLineSeries* upper_;
    QtCharts::QLineSeries* lower_;
    QtCharts::QAreaSeries* band_;
    QtCharts::QValueAxis* generationAxis_;
    QtCharts::QValueAxis* fitnessAxis_;
};

}  // namespace calligraphy::ui
