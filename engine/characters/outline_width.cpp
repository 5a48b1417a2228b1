// SPDX-License-Identifier: Apache-2.0
#include "characters/outline_width.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace calligraphy {

namespace {

constexpr double kUnitsPerPixel = 2.0;
constexpr int kMarginPixels = 3;
constexpr double kEndFloor = 0.5;

}  // namespace

WidthProfile strokeWidthProfile(const StrokeRecord& stroke, int samples) {
    if (samples < 2) {
        throw std::invalid_argument("strokeWidthProfile: at least 2 samples");
    }
    WidthProfile profile;
    if (stroke.median.empty()) {
        return profile;
    }
    std::vector<PlanePoint> median;
    for (const Point2& p : stroke.median) {
        median.push_back({p.x, p.y});
    }
    profile.median = resampleByArcLength(median, samples);

    const std::vector<Polyline> polygons = flattenOutline(stroke.outline);
    std::vector<Point2> all;
    for (const Polyline& polygon : polygons) {
        all.insert(all.end(), polygon.begin(), polygon.end());
    }
    for (const PlanePoint& p : profile.median) {
        all.push_back({static_cast<float>(p.x), static_cast<float>(p.y)});
    }
    const Bounds bounds = boundsOf(all);
    const int width =
        static_cast<int>(std::ceil(bounds.width() / kUnitsPerPixel)) + 2 * kMarginPixels;
    const int height =
        static_cast<int>(std::ceil(bounds.height() / kUnitsPerPixel)) + 2 * kMarginPixels;
    const auto column = [&](double x) {
        return (x - bounds.minX) / kUnitsPerPixel + kMarginPixels;
    };
    const auto row = [&](double y) { return (bounds.maxY - y) / kUnitsPerPixel + kMarginPixels; };

    cv::Mat mask = cv::Mat::zeros(height, width, CV_8UC1);
    for (const Polyline& polygon : polygons) {
        std::vector<cv::Point> contour;
        for (const Point2& p : polygon) {
            contour.emplace_back(static_cast<int>(std::lround(column(p.x))),
                                 static_cast<int>(std::lround(row(p.y))));
        }
        cv::fillPoly(mask, std::vector<std::vector<cv::Point>>{contour}, cv::Scalar(255));
    }
    cv::Mat distance;
    cv::distanceTransform(mask, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
    for (const PlanePoint& p : profile.median) {
        const int c = std::clamp(static_cast<int>(std::lround(column(p.x))), 0, width - 1);
        const int r = std::clamp(static_cast<int>(std::lround(row(p.y))), 0, height - 1);
        profile.halfWidth.push_back(distance.at<float>(r, c) * kUnitsPerPixel);
    }
    std::vector<double> sorted = profile.halfWidth;
    std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
    profile.typicalHalfWidth = sorted[sorted.size() / 2];
    for (double& h : profile.halfWidth) {
        h = std::max(h, kEndFloor * profile.typicalHalfWidth);
    }
    return profile;
}

}  // namespace calligraphy
