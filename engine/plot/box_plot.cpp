// SPDX-License-Identifier: Apache-2.0
#include "plot/box_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/atomic_file.h"
#include "core/statistics.h"
#include "plot/plot_text.h"

namespace calligraphy {

namespace {

constexpr int kPanelWidth = 420, kPanelHeight = 330;
constexpr int kLeft = 52, kRight = 14, kTop = 34, kBottom = 40;
constexpr int kTitleHeight = 44;
const cv::Scalar kInk(40, 40, 40), kGrid(225, 225, 225), kAxis(120, 120, 120);
// Box fill per group, worst to best: vermilion, ochre, pine (BGR).
const cv::Scalar kFills[] = {cv::Scalar(80, 90, 215), cv::Scalar(70, 170, 225),
                             cv::Scalar(110, 160, 60)};

void drawPanel(cv::Mat& image, const BoxPlotPanel& panel, cv::Point offset, double yMin,
               double yMax, double yStep) {
    const int plotLeft = offset.x + kLeft, plotRight = offset.x + kPanelWidth - kRight;
    const int plotTop = offset.y + kTop, plotBottom = offset.y + kPanelHeight - kBottom;
    auto toY = [&](double value) {
        const double t = (std::clamp(value, yMin, yMax) - yMin) / (yMax - yMin);
        return static_cast<int>(std::lround(plotBottom - t * (plotBottom - plotTop)));
    };
    plotText(image, panel.title, {offset.x + kPanelWidth / 2, offset.y + 22}, 0.55, kInk, 1, true);
    for (double y = yMin; y <= yMax + 1e-9; y += yStep) {
        cv::line(image, {plotLeft, toY(y)}, {plotRight, toY(y)}, kGrid, 1);
        char label[16];
        std::snprintf(label, sizeof label, "%.1f", y);
        plotText(image, label, {offset.x + 12, toY(y) + 5}, 0.42, kAxis);
    }
    cv::rectangle(image, {plotLeft, plotTop}, {plotRight, plotBottom}, kAxis, 1);
    const int groups = static_cast<int>(panel.groups.size());
    const double slot = static_cast<double>(plotRight - plotLeft) / std::max(1, groups);
    for (int g = 0; g < groups; ++g) {
        const std::vector<double>& values = panel.groups[static_cast<std::size_t>(g)];
        const int centre = static_cast<int>(plotLeft + slot * (g + 0.5));
        const int half = static_cast<int>(slot * 0.22);
        if (g < static_cast<int>(panel.groupLabels.size())) {
            plotText(image, panel.groupLabels[static_cast<std::size_t>(g)],
                     {centre, plotBottom + 22}, 0.45, kInk, 1, true);
        }
        if (values.empty()) {
            continue;
        }
        const double q1 = quantile(values, 0.25), q2 = median(values), q3 = quantile(values, 0.75);
        const double iqr = q3 - q1;
        double low = q1, high = q3;
        for (const double v : values) {
            if (v >= q1 - 1.5 * iqr)
                low = std::min(low, v);
            if (v <= q3 + 1.5 * iqr)
                high = std::max(high, v);
        }
        const cv::Scalar fill = kFills[std::min(g, 2)];
        cv::line(image, {centre, toY(high)}, {centre, toY(q3)}, kInk, 1, cv::LINE_AA);
        cv::line(image, {centre, toY(q1)}, {centre, toY(low)}, kInk, 1, cv::LINE_AA);
        cv::line(image, {centre - half / 2, toY(high)}, {centre + half / 2, toY(high)}, kInk, 1,
                 cv::LINE_AA);
        cv::line(image, {centre - half / 2, toY(low)}, {centre + half / 2, toY(low)}, kInk, 1,
                 cv::LINE_AA);
        cv::rectangle(image, {centre - half, toY(q3)}, {centre + half, toY(q1)}, fill, cv::FILLED);
        cv::rectangle(image, {centre - half, toY(q3)}, {centre + half, toY(q1)}, kInk, 1);
        cv::line(image, {centre - half, toY(q2)}, {centre + half, toY(q2)}, kInk, 2);
        for (const double v : values) {
            if (v < low || v > high) {
                cv::circle(image, {centre, toY(v)}, 2, kInk, 1, cv::LINE_AA);
            }
        }
    }
}

}  // namespace

std::vector<std::uint8_t> renderBoxPlots(const std::vector<BoxPlotPanel>& panels, int columns,
                                         const std::string& title, double yMin, double yMax,
                                         double yStep) {
    columns = std::max(1, std::min(columns, static_cast<int>(panels.size())));
    const int rows = (static_cast<int>(panels.size()) + columns - 1) / columns;
    cv::Mat image(kTitleHeight + rows * kPanelHeight, columns * kPanelWidth, CV_8UC3,
                  cv::Scalar(255, 255, 255));
    plotText(image, title, {image.cols / 2, 30}, 0.75, kInk, 2, true);
    for (std::size_t i = 0; i < panels.size(); ++i) {
        const cv::Point offset(
            static_cast<int>(i % static_cast<std::size_t>(columns)) * kPanelWidth,
            kTitleHeight + static_cast<int>(i / static_cast<std::size_t>(columns)) * kPanelHeight);
        drawPanel(image, panels[i], offset, yMin, yMax, yStep);
    }
    std::vector<std::uint8_t> png;
    cv::imencode(".png", image, png);
    return png;
}

void writeBoxPlotPng(const std::vector<BoxPlotPanel>& panels, int columns, const std::string& title,
                     const std::filesystem::path& path, double yMin, double yMax, double yStep) {
    writeFileAtomically(path, renderBoxPlots(panels, columns, title, yMin, yMax, yStep));
}

}  // namespace calligraphy
