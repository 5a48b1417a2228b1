// SPDX-License-Identifier: Apache-2.0
#pragma once

// Private to plot/ (not installed: it speaks OpenCV): the text of the figures.

#include <string>

#include <opencv2/core.hpp>

namespace calligraphy {

/// One line in OpenCV's Hershey sans-serif at `scale`, anti-aliased, its baseline starting at
/// `origin` — or centred on origin.x when `centred`.
void plotText(cv::Mat& image, const std::string& line, cv::Point origin, double scale,
              const cv::Scalar& colour, int thickness = 1, bool centred = false);

}  // namespace calligraphy
