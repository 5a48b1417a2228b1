// SPDX-License-Identifier: Apache-2.0
#include "evolution/fitness_chart.h"

#include <QtCharts/QAreaSeries>
#include <QtCharts/QLineSeries>
#include <QtCharts/QValueAxis>

namespace calligraphy::ui {

using namespace QtCharts;

FitnessChart::FitnessChart(QWidget* parent)
    : QChartView(parent),
      mean_(new QLineSeries),
      best_(new QLineSeries),
      upper_(new QLineSeries),
      lower_(new QLineSeries),
      generationAxis_(new QValueAxis),
      fitnessAxis_(new QValueAxis) {
    auto* chart = new QChart;
    chart->setAnimationOptions(QChart::NoAnimation);  // animations would lag behind the run
    band_ = new QAreaSeries(upper_, lower_);
    band_->setName(tr("min–max"));
    QColor bandColour(70, 130, 180, 70);
    band_->setBrush(bandColour);
    band_->setPen(QPen(bandColour.darker(), 0));
    mean_->setName(tr("mean"));
    mean_->setPen(QPen(QColor(30, 80, 160), 2));
    best_->setName(tr("best so far"));
    best_->setPen(QPen(QColor(200, 60, 40), 2));
    chart->addSeries(band_);
    chart->addSeries(mean_);
    chart->addSeries(best_);
    generationAxis_->setTitleText(tr("generation"));
    generationAxis_->setLabelFormat(QStringLiteral("%d"));
    // The class fitness or the paper's Eq. 14, whichever the run learns with.
    fitnessAxis_->setTitleText(tr("fitness"));
    fitnessAxis_->setRange(0, 1);
    chart->addAxis(generationAxis_, Qt::AlignBottom);
    chart->addAxis(fitnessAxis_, Qt::AlignLeft);
    for (QAbstractSeries* series : chart->series()) {
        series->attachAxis(generationAxis_);
        series->attachAxis(fitnessAxis_);
    }
    chart->legend()->setAlignment(Qt::AlignBottom);
    QFont legendFont = chart->legend()->font();
    legendFont.setPointSizeF(legendFont.pointSizeF() * 0.85);
    chart->legend()->setFont(legendFont);
    setChart(chart);
    setRenderHint(QPainter::Antialiasing);
    setMinimumSize(320, 220);
    reset(1);
}

void FitnessChart::reset(int generations) {
    for (QLineSeries* series : {mean_, best_, upper_, lower_}) {
        series->clear();
    }
    // At least 0…4 with five ticks: whole-number labels never repeat (0, 0, 1 for a 0…1 axis).
    generationAxis_->setTickCount(5);
    generationAxis_->setRange(0, std::max(4, generations));
}

void FitnessChart::showHistory(const std::vector<DeLogLine>& history, int generations) {
    reset(generations);
    QVector<QPointF> mean, best, upper, lower;
    for (const DeLogLine& line : history) {
        mean << QPointF(line.generation, line.mean);
        best << QPointF(line.generation, line.best);
        upper << QPointF(line.generation, line.max);
        lower << QPointF(line.generation, line.min);
    }
    // One replace per series: a whole history appears in one repaint.
    mean_->replace(mean);
    best_->replace(best);
    upper_->replace(upper);
    lower_->replace(lower);
}

void FitnessChart::append(const std::vector<DeLogLine>& lines) {
    for (const DeLogLine& line : lines) {
        mean_->append(line.generation, line.mean);
        best_->append(line.generation, line.best);
        upper_->append(line.generation, line.max);
        lower_->append(line.generation, line.min);
    }
}

int FitnessChart::pointCount() const {
    return mean_->count();
}

}  // namespace calligraphy::ui
