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

}  // namespace calligraphy
