// SPDX-License-Identifier: Apache-2.0
#include "characters/ink_metrics.h"

#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "characters/em_square.h"
#include "core/opencv_image.h"

namespace calligraphy {

namespace {

cv::Mat inkMask(const GrayImage& image) {
    cv::Mat mask;
    cv::threshold(asMat(image), mask, 0.5, 255, cv::THRESH_BINARY);
    mask.convertTo(mask, CV_8U);
    return mask;
}

// Mean over `from`'s ink of the distance (px) to `to`'s nearest ink pixel.
double meanDistance(const cv::Mat& from, const cv::Mat& to) {
    cv::Mat background;
    cv::bitwise_not(to, background);  // distanceTransform measures to the nearest zero
    cv::Mat distance;
    cv::distanceTransform(background, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
    return cv::mean(distance, from)[0];
}

}  // namespace

InkComparison compareInk(const GrayImage& written, const GrayImage& reference) {
    if (written.width != reference.width || written.height != reference.height) {
        throw std::invalid_argument("compareInk: the images differ in size");
    }
    const cv::Mat a = inkMask(written), b = inkMask(reference);
    cv::Mat both, either, exclusive;
    cv::bitwise_and(a, b, both);
    cv::bitwise_or(a, b, either);
    cv::bitwise_xor(a, b, exclusive);
    InkComparison result;
    result.writtenPixels = static_cast<std::size_t>(cv::countNonZero(a));
    result.referencePixels = static_cast<std::size_t>(cv::countNonZero(b));
    result.xorPixels = static_cast<std::size_t>(cv::countNonZero(exclusive));
    const int unionCount = cv::countNonZero(either);
    result.iou = unionCount == 0 ? 1.0 : cv::countNonZero(both) / static_cast<double>(unionCount);
    if (result.writtenPixels == 0 && result.referencePixels == 0) {
        result.chamferUnits = 0;
    } else if (result.writtenPixels == 0 || result.referencePixels == 0) {
        result.chamferUnits = -1;
    } else {
        const double unitsPerPixel = kEmUnits / written.width;
        result.chamferUnits = 0.5 * (meanDistance(a, b) + meanDistance(b, a)) * unitsPerPixel;
    }
    return result;
}

}  // namespace calligraphy
