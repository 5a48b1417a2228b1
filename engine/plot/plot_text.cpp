// SPDX-License-Identifier: Apache-2.0
#include "plot/plot_text.h"

#include <opencv2/imgproc.hpp>

namespace calligraphy {

void plotText(cv::Mat& image, const std::string& line, cv::Point origin, double scale,
              const cv::Scalar& colour, int thickness, bool centred) {
    int baseline = 0;
    const cv::Size size =
        cv::getTextSize(line, cv::FONT_HERSHEY_SIMPLEX, scale, thickness, &baseline);
    if (centred) {
        origin.x -= size.width / 2;
    }
    cv::putText(image, line, origin, cv::FONT_HERSHEY_SIMPLEX, scale, colour, thickness,
                cv::LINE_AA);
}

void plotLegend(cv::Mat& image, int left, int y, const std::vector<LegendKey>& keys,
                const cv::Scalar& ink) {
    int x = left;
    for (const LegendKey& key : keys) {
        if (key.swatch == LegendKey::Swatch::Line) {
            cv::line(image, {x, y}, {x + 22, y}, key.colour, 2, cv::LINE_AA);
        } else {
            cv::rectangle(image, {x, y - 5}, {x + 22, y + 5}, key.colour, cv::FILLED);
        }
        plotText(image, key.label, {x + 28, y + 5}, 0.4, ink);
        x += key.advance;
    }
}

}  // namespace calligraphy
