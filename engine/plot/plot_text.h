// SPDX-License-Identifier: Apache-2.0
#pragma once

// Private to plot/ (not installed: it speaks OpenCV): the text of the figures.

#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace calligraphy {

/// One line in OpenCV's Hershey sans-serif at `scale`, anti-aliased, its baseline starting at
/// `origin` — or centred on origin.x when `centred`.
void plotText(cv::Mat& image, const std::string& line, cv::Point origin, double scale,
              const cv::Scalar& colour, int thickness = 1, bool centred = false);

/// One key of a legend: a 22-pixel swatch, a line of the curve's colour or a filled box of the
/// band's, then its label; `advance` is how far the next key starts from this one's.
struct LegendKey {
    enum class Swatch { Line, Band };
    std::string label;
    cv::Scalar colour;
    Swatch swatch = Swatch::Line;
    int advance = 0;
};

/// A legend in one row above a plot, from x = `left` on the row `y`, so that it never hides a
/// curve: what every figure with curves and bands draws the same way.
void plotLegend(cv::Mat& image, int left, int y, const std::vector<LegendKey>& keys,
                const cv::Scalar& ink);

}  // namespace calligraphy
