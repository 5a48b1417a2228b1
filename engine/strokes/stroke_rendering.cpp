// SPDX-License-Identifier: Apache-2.0
#include "strokes/stroke_rendering.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "core/opencv_image.h"

namespace calligraphy {

namespace {

// Sub-pixel precision of cv::fillPoly: coordinates are fixed-point with this many bits.
constexpr int kFixedPointShift = 4;
// Render resolution for scored images: the longer side of the stroke gets this many pixels
// before it is area-averaged down to 24, i.e. about 10×10 samples per output pixel.
constexpr int kStrokeResolution = 240;
constexpr int kMarginPixels = 8;

}  // namespace

std::vector<Polyline> transformPolygons(std::vector<Polyline> polygons,
                                        const Augmentation& augmentation) {
    std::vector<Point2> all;
    for (const Polyline& polygon : polygons) {
        all.insert(all.end(), polygon.begin(), polygon.end());
    }
    const Bounds bounds = boundsOf(all);
    const double cx = 0.5 * (bounds.minX + bounds.maxX), cy = 0.5 * (bounds.minY + bounds.maxY);
    const double angle = augmentation.rotationDegrees * M_PI / 180.0;
    const double c = std::cos(angle), s = std::sin(angle);
    for (Polyline& polygon : polygons) {
        for (Point2& point : polygon) {
            double x = point.x - cx, y = point.y - cy;
            x += augmentation.shear * y;
            x *= augmentation.scaleX;
            y *= augmentation.scaleY;
            point = {static_cast<float>(cx + c * x - s * y),
                     static_cast<float>(cy + s * x + c * y)};
        }
    }
    return polygons;
}

GrayImage rasterizeOutlines(const std::vector<Polyline>& polygons, int resolution,
                            double thicknessUnits, RasterFrame* frame) {
    std::vector<Point2> all;
    for (const Polyline& polygon : polygons) {
        all.insert(all.end(), polygon.begin(), polygon.end());
    }
    const Bounds bounds = boundsOf(all);
    const double longer = std::max({bounds.width(), bounds.height(), 1.0f});
    const double scale = resolution / longer;
    // Room for a thickened edge as well as the anti-aliasing fringe.
    const int margin =
        kMarginPixels + static_cast<int>(std::ceil(std::max(0.0, thicknessUnits) * scale));
    const int width = static_cast<int>(std::ceil(bounds.width() * scale)) + 2 * margin;
    const int height = static_cast<int>(std::ceil(bounds.height() * scale)) + 2 * margin;
    if (frame != nullptr) {
        *frame = {bounds.minX, bounds.maxY, scale, static_cast<double>(margin)};
    }

    std::vector<std::vector<cv::Point>> contours;
    const double fixed = 1 << kFixedPointShift;
    for (const Polyline& polygon : polygons) {
        std::vector<cv::Point> contour;
        for (const Point2& point : polygon) {
            // Font y grows upwards, image rows grow downwards.
            contour.emplace_back(
                static_cast<int>(std::lround(((point.x - bounds.minX) * scale + margin) * fixed)),
                static_cast<int>(std::lround(((bounds.maxY - point.y) * scale + margin) * fixed)));
        }
        contours.push_back(std::move(contour));
    }
    cv::Mat canvas = cv::Mat::zeros(height, width, CV_8UC1);
    cv::fillPoly(canvas, contours, cv::Scalar(255), cv::LINE_AA, kFixedPointShift);

    GrayImage image(width, height);
    cv::Mat ink = asMat(image);
    canvas.convertTo(ink, CV_32F, 1.0 / 255.0);
    if (thicknessUnits != 0) {
        // Move the edge along the signed distance to it, which keeps the anti-aliasing: a pixel
        // at signed distance d from the edge gets coverage clamp(d + offset + 0.5).
        cv::Mat inside = canvas >= 128, outside = canvas < 128, dIn, dOut;
        cv::distanceTransform(inside, dIn, cv::DIST_L2, cv::DIST_MASK_PRECISE);
        cv::distanceTransform(outside, dOut, cv::DIST_L2, cv::DIST_MASK_PRECISE);
        cv::Mat signedDistance = dIn - dOut;
        signedDistance += thicknessUnits * scale + 0.5;
        cv::min(cv::max(signedDistance, 0.0), 1.0, ink);
    }
    return image;
}

GrayImage renderStrokeImage(const OutlinePath& outline, const Augmentation& augmentation,
                            const NormalizationSpec& spec) {
    std::vector<Polyline> polygons = flattenOutline(outline);
    if (!augmentation.isIdentity()) {
        polygons = transformPolygons(std::move(polygons), augmentation);
    }
    return normalizeInkImage(rasterizeOutlines(polygons, kStrokeResolution, augmentation.thickness),
                             spec);
}

}  // namespace calligraphy
