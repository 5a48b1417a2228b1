// SPDX-License-Identifier: Apache-2.0
#include "plot/fitness_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/atomic_file.h"
#include "core/errors.h"
#include "plot/plot_text.h"

namespace calligraphy {

namespace {

constexpr int kPanelWidth = 460, kPanelHeight = 350;
// The top margin holds the title and, below it, the legend row (outside the data).
constexpr int kLeft = 58, kRight = 16, kTop = 62, kBottom = 48;
constexpr int kTitleHeight = 44;
// BGR: ink, grid, axis; the band is a pale blue, the mean a deep blue, the best vermilion.
const cv::Scalar kInk(40, 40, 40), kGrid(228, 228, 228), kAxis(120, 120, 120);
const cv::Scalar kBand(240, 214, 190), kMean(150, 80, 30), kBest(40, 60, 200);

// A "nice" tick step (1, 2 or 5 × 10^k) giving about `target` intervals over `range`.
double niceStep(double range, int target) {
    const double raw = range / std::max(1, target);
    const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
    for (const double factor : {1.0, 2.0, 5.0, 10.0}) {
        if (raw <= factor * magnitude) {
            return factor * magnitude;
        }
    }
    return 10.0 * magnitude;
}

void drawPanel(cv::Mat& image, const FitnessCurvePanel& panel, cv::Point offset) {
    const int plotLeft = offset.x + kLeft, plotRight = offset.x + kPanelWidth - kRight;
    const int plotTop = offset.y + kTop, plotBottom = offset.y + kPanelHeight - kBottom;
    const int n = static_cast<int>(panel.mean.size());
    double lowest = 1.0;
    for (int i = 0; i < n; ++i) {
        lowest = std::min({lowest, panel.min[static_cast<std::size_t>(i)],
                           panel.mean[static_cast<std::size_t>(i)]});
    }
    const double yMin = std::max(0.0, std::floor(lowest * 10.0) / 10.0);
    const double yMax = 1.0;
    const double xMax = std::max(2, n);  // generations 1…n on [1, xMax]
    auto toX = [&](double generation) {
        return static_cast<int>(
            std::lround(plotLeft + (generation - 1.0) / (xMax - 1.0) * (plotRight - plotLeft)));
    };
    auto toY = [&](double value) {
        const double t = (std::clamp(value, yMin, yMax) - yMin) / (yMax - yMin);
        return static_cast<int>(std::lround(plotBottom - t * (plotBottom - plotTop)));
    };
    plotText(image, panel.title, {offset.x + kPanelWidth / 2, offset.y + 22}, 0.55, kInk, 1, true);
    const double yStep = niceStep(yMax - yMin, 5);
    // Ticks on multiples of the step (0.4, 0.6, …), whatever the lowest value shown.
    for (double y = std::ceil(yMin / yStep - 1e-9) * yStep; y <= yMax + 1e-9; y += yStep) {
        cv::line(image, {plotLeft, toY(y)}, {plotRight, toY(y)}, kGrid, 1);
        char label[16];
        std::snprintf(label, sizeof label, "%.2f", y);
        plotText(image, label, {offset.x + 12, toY(y) + 5}, 0.4, kAxis);
    }
    const double xStep = std::max(1.0, niceStep(xMax, 5));
    for (double x = xStep; x <= xMax + 1e-9; x += xStep) {
        cv::line(image, {toX(x), plotBottom}, {toX(x), plotBottom + 4}, kAxis, 1);
        char label[16];
        std::snprintf(label, sizeof label, "%.0f", x);
        plotText(image, label, {toX(x), plotBottom + 18}, 0.4, kAxis, 1, true);
    }
    plotText(image, "generation", {(plotLeft + plotRight) / 2, plotBottom + 38}, 0.45, kInk, 1,
             true);
    plotText(image, "fitness", {offset.x + 8, plotTop - 9}, 0.42, kInk);

    // The min-max band as one filled polygon: the max edge forwards, the min edge back.
    std::vector<cv::Point> band;
    for (int i = 0; i < n; ++i) {
        band.emplace_back(toX(i + 1), toY(panel.max[static_cast<std::size_t>(i)]));
    }
    for (int i = n - 1; i >= 0; --i) {
        band.emplace_back(toX(i + 1), toY(panel.min[static_cast<std::size_t>(i)]));
    }
    cv::fillPoly(image, std::vector<std::vector<cv::Point>>{band}, kBand, cv::LINE_AA);
    auto curve = [&](const std::vector<double>& values, const cv::Scalar& colour, int thickness) {
        std::vector<cv::Point> points;
        for (int i = 0; i < n; ++i) {
            points.emplace_back(toX(i + 1), toY(values[static_cast<std::size_t>(i)]));
        }
        cv::polylines(image, points, false, colour, thickness, cv::LINE_AA);
    };
    curve(panel.mean, kMean, 2);
    curve(panel.best, kBest, 2);
    cv::rectangle(image, {plotLeft, plotTop}, {plotRight, plotBottom}, kAxis, 1);

    // Legend: one row above the plot, right-aligned, so it never hides a curve.
    plotLegend(image, plotRight - 330, plotTop - 14,
               {{"best so far", kBest, LegendKey::Swatch::Line, 130},
                {"mean", kMean, LegendKey::Swatch::Line, 85},
                {"min - max", kBand, LegendKey::Swatch::Band, 0}},
               kInk);
}

}  // namespace

std::vector<std::uint8_t> renderFitnessPlots(const std::vector<FitnessCurvePanel>& panels,
                                             int columns, const std::string& title) {
    for (const FitnessCurvePanel& panel : panels) {
        const std::size_t n = panel.mean.size();
        if (n == 0 || panel.min.size() != n || panel.max.size() != n || panel.best.size() != n) {
            throw InputError("fitness plot '" + panel.title +
                             "': mean, min, max and best need the same, non-zero length");
        }
    }
    columns = std::max(1, std::min(columns, static_cast<int>(panels.size())));
    const int rows = (static_cast<int>(panels.size()) + columns - 1) / columns;
    cv::Mat image(kTitleHeight + std::max(1, rows) * kPanelHeight, columns * kPanelWidth, CV_8UC3,
                  cv::Scalar(255, 255, 255));
    plotText(image, title, {image.cols / 2, 30}, 0.75, kInk, 2, true);
    for (std::size_t i = 0; i < panels.size(); ++i) {
        const cv::Point offset(
            static_cast<int>(i % static_cast<std::size_t>(columns)) * kPanelWidth,
            kTitleHeight + static_cast<int>(i / static_cast<std::size_t>(columns)) * kPanelHeight);
        drawPanel(image, panels[i], offset);
    }
    std::vector<std::uint8_t> png;
    cv::imencode(".png", image, png);
    return png;
}

void writeFitnessPlotPng(const std::vector<FitnessCurvePanel>& panels, int columns,
                         const std::string& title, const std::filesystem::path& path) {
    writeFileAtomically(path, renderFitnessPlots(panels, columns, title));
}

}  // namespace calligraphy
