// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace calligraphy {

/// One panel of a box-plot figure: a title and groups of values (e.g. scores by grade).
struct BoxPlotPanel {
    std::string title;                        ///< ASCII (drawn with OpenCV's Hershey font)
    std::vector<std::string> groupLabels;     ///< one per group, ASCII
    std::vector<std::vector<double>> groups;  ///< the values of each group
};

/// Draws panels in a grid, `columns` wide, like the paper's Fig. 6: per group a box from the
/// first to the third quartile with the median, Tukey whiskers (the furthest values within
/// 1.5 IQR of the box) and the values beyond as dots. The y axis runs from yMin to yMax with
/// grid lines every `yStep`. Returns the PNG bytes.
std::vector<std::uint8_t> renderBoxPlots(const std::vector<BoxPlotPanel>& panels, int columns,
                                         const std::string& title, double yMin = 0, double yMax = 1,
                                         double yStep = 0.2);

/// renderBoxPlots, written atomically to `path`.
void writeBoxPlotPng(const std::vector<BoxPlotPanel>& panels, int columns, const std::string& title,
                     const std::filesystem::path& path, double yMin = 0, double yMax = 1,
                     double yStep = 0.2);

}  // namespace calligraphy
