// SPDX-License-Identifier: Apache-2.0
#include "characters/round_pen.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "characters/em_square.h"
#include "characters/outline_width.h"
#include "core/opencv_image.h"

namespace calligraphy {

namespace {

constexpr int kFixedPointShift = 4;

}  // namespace

GrayImage roundPenImage(const CharacterRecord& character, int pixels) {
    double halfWidth = 0;
    for (const StrokeRecord& stroke : character.strokes) {
        halfWidth += strokeWidthProfile(stroke).typicalHalfWidth;
    }
    halfWidth /= static_cast<double>(std::max<std::size_t>(1, character.strokes.size()));
    const double scale = pixels / kEmUnits;
    const double fixed = 1 << kFixedPointShift;
    // cv::line draws thick lines with round caps, and so round joins along a polyline.
    const int thickness = std::max(1, static_cast<int>(std::lround(2 * halfWidth * scale)));
    cv::Mat canvas = cv::Mat::zeros(pixels, pixels, CV_8UC1);
    const auto pixel = [&](const Point2& p) {
        return cv::Point(static_cast<int>(std::lround(p.x * scale * fixed)),
                         static_cast<int>(std::lround((kEmTop - p.y) * scale * fixed)));
    };
    for (const StrokeRecord& stroke : character.strokes) {
        for (std::size_t i = 0; i < stroke.median.size(); ++i) {
            // A one-point median is a dot: a line from the point to itself.
            const Point2& next = stroke.median[std::min(i + 1, stroke.median.size() - 1)];
            cv::line(canvas, pixel(stroke.median[i]), pixel(next), cv::Scalar(255), thickness,
                     cv::LINE_AA, kFixedPointShift);
        }
    }
    GrayImage image(pixels, pixels);
    canvas.convertTo(asMat(image), CV_32F, 1.0 / 255.0);
    return image;
}

}  // namespace calligraphy
