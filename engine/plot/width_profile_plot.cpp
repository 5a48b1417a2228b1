// SPDX-License-Identifier: Apache-2.0
#include "plot/width_profile_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/errors.h"
#include "plot/plot_text.h"

namespace calligraphy {

namespace {

constexpr int kWidth = 460, kHeight = 300;
constexpr int kLeft = 52, kRight = 16, kTop = 62, kBottom = 48;
// BGR, as the fitness curves: ink, grid, axis; the real band pale blue, the learnt vermilion.
const cv::Scalar kInk(40, 40, 40), kGrid(228, 228, 228), kAxis(120, 120, 120);
const cv::Scalar kBand(240, 214, 190), kRealMedian(150, 120, 100), kLearnt(40, 60, 200);

}  // namespace

std::vector<std::uint8_t> renderWidthProfilePlot(const WidthProfilePanel& panel) {
    const std::size_t n = panel.fractions.size();
    if (n == 0 || panel.realLow.size() != n || panel.realMedian.size() != n ||
        panel.realHigh.size() != n || panel.learnt.size() != n) {
        throw InputError("width profile plot '" + panel.title +
                         "': stations, real band, real median and learnt need the same, "
                         "non-zero length");
    }
    cv::Mat image(kHeight, kWidth, CV_8UC3, cv::Scalar(255, 255, 255));
    const int plotLeft = kLeft, plotRight = kWidth - kRight;
    const int plotTop = kTop, plotBottom = kHeight - kBottom;
    double highest = 0;
    for (std::size_t i = 0; i < n; ++i) {
        highest = std::max({highest, panel.realHigh[i], panel.learnt[i]});
    }
    const double yStep = highest > 4 ? 2.0 : highest > 2 ? 1.0 : 0.5;
    const double yMax = std::max(yStep, std::ceil(highest / yStep) * yStep);
    const auto toX = [&](double fraction) {
        return static_cast<int>(std::lround(plotLeft + fraction * (plotRight - plotLeft)));
    };
    const auto toY = [&](double mm) {
        return static_cast<int>(
            std::lround(plotBottom - std::clamp(mm / yMax, 0.0, 1.0) * (plotBottom - plotTop)));
    };
    plotText(image, panel.title, {kWidth / 2, 22}, 0.55, kInk, 1, true);
    for (double y = 0; y <= yMax + 1e-9; y += yStep) {
        cv::line(image, {plotLeft, toY(y)}, {plotRight, toY(y)}, kGrid, 1);
        char label[16];
        std::snprintf(label, sizeof label, "%.1f", y);
        plotText(image, label, {12, toY(y) + 5}, 0.4, kAxis);
    }
    for (int k = 0; k <= 4; ++k) {
        const double x = k / 4.0;
        cv::line(image, {toX(x), plotBottom}, {toX(x), plotBottom + 4}, kAxis, 1);
        char label[16];
        std::snprintf(label, sizeof label, "%.2g", x);
        plotText(image, label, {toX(x), plotBottom + 18}, 0.4, kAxis, 1, true);
    }
    plotText(image, "fraction of the stroke's length",
             {(plotLeft + plotRight) / 2, plotBottom + 38}, 0.45, kInk, 1, true);
    plotText(image, "width, mm", {8, plotTop - 9}, 0.42, kInk);

    std::vector<cv::Point> band;
    for (std::size_t i = 0; i < n; ++i) {
        band.emplace_back(toX(panel.fractions[i]), toY(panel.realHigh[i]));
    }
    for (std::size_t i = n; i-- > 0;) {
        band.emplace_back(toX(panel.fractions[i]), toY(panel.realLow[i]));
    }
    cv::fillPoly(image, std::vector<std::vector<cv::Point>>{band}, kBand, cv::LINE_AA);
    for (std::size_t i = 0; i + 1 < n; ++i) {  // the real median dashed: every other span
        if (i % 2 == 0) {
            cv::line(image, {toX(panel.fractions[i]), toY(panel.realMedian[i])},
                     {toX(panel.fractions[i + 1]), toY(panel.realMedian[i + 1])}, kRealMedian, 2,
                     cv::LINE_AA);
        }
    }
    std::vector<cv::Point> learnt;
    for (std::size_t i = 0; i < n; ++i) {
        learnt.emplace_back(toX(panel.fractions[i]), toY(panel.learnt[i]));
    }
    cv::polylines(image, learnt, false, kLearnt, 2, cv::LINE_AA);
    cv::rectangle(image, {plotLeft, plotTop}, {plotRight, plotBottom}, kAxis, 1);

    plotLegend(image, plotRight - 330, plotTop - 14,
               {{"learnt", kLearnt, LegendKey::Swatch::Line, 90},
                {"real median", kRealMedian, LegendKey::Swatch::Line, 120},
                {"real 10-90 %", kBand, LegendKey::Swatch::Band, 0}},
               kInk);

    std::vector<std::uint8_t> png;
    cv::imencode(".png", image, png);
    return png;
}

}  // namespace calligraphy
