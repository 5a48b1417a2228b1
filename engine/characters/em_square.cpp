// SPDX-License-Identifier: Apache-2.0
#include "characters/em_square.h"

#include <cmath>

#include <opencv2/imgproc.hpp>

#include "core/opencv_image.h"

namespace calligraphy {

namespace {

// cv::fillPoly's sub-pixel precision: coordinates are fixed-point with this many bits.
constexpr int kFixedPointShift = 4;

}  // namespace

PlanePoint characterFrameOf(const PlanePoint& font) {
    return {font.x / kEmUnits, (font.y - kEmBottom) / kEmUnits};
}

PlanePoint fontUnitsOf(const PlanePoint& characterFrame) {
    return {characterFrame.x * kEmUnits, characterFrame.y * kEmUnits + kEmBottom};
}

GrayImage emSquareImage(const std::vector<const OutlinePath*>& outlines, int pixels) {
    const double scale = pixels / kEmUnits * (1 << kFixedPointShift);
    std::vector<std::vector<cv::Point>> contours;
    for (const OutlinePath* outline : outlines) {
        for (const Polyline& polygon : flattenOutline(*outline)) {
            std::vector<cv::Point> contour;
            for (const Point2& point : polygon) {
                contour.emplace_back(static_cast<int>(std::lround(point.x * scale)),
                                     static_cast<int>(std::lround((kEmTop - point.y) * scale)));
            }
            contours.push_back(std::move(contour));
        }
    }
    cv::Mat canvas = cv::Mat::zeros(pixels, pixels, CV_8UC1);
    // One polygon per stroke, filled one at a time: the strokes overlap, and filling them
    // together would let the even-odd rule cut the overlaps out.
    for (const auto& contour : contours) {
        cv::fillPoly(canvas, std::vector<std::vector<cv::Point>>{contour}, cv::Scalar(255),
                     cv::LINE_AA, kFixedPointShift);
    }
    GrayImage image(pixels, pixels);
    canvas.convertTo(asMat(image), CV_32F, 1.0 / 255.0);
    return image;
}

GrayImage glyphImage(const CharacterRecord& character, int pixels) {
    std::vector<const OutlinePath*> outlines;
    for (const StrokeRecord& stroke : character.strokes) {
        outlines.push_back(&stroke.outline);
    }
    return emSquareImage(outlines, pixels);
}

GrayImage strokeOutlineImage(const StrokeRecord& stroke, int pixels) {
    return emSquareImage({&stroke.outline}, pixels);
}

}  // namespace calligraphy
