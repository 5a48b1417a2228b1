// SPDX-License-Identifier: Apache-2.0
#include "plot/mean_path_plot.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/errors.h"
#include "trajectory/smooth_path.h"

namespace calligraphy {

namespace {

const cv::Scalar kPaper(250, 250, 250), kPath(150, 80, 30), kWidth(225, 215, 205),
    kStart(60, 160, 40), kEnd(40, 60, 200), kLabel(40, 40, 40);

constexpr int kSamples = 200;

}  // namespace

std::vector<std::uint8_t> renderMeanPathPlot(const StrokeTrajectory& meanPath,
                                             const std::string& title, int size) {
    if (meanPath.points.size() < 2) {
        throw InputError("a mean path needs at least two points");
    }
    const std::vector<TrajectoryPoint> points = orderedPoints(meanPath);
    const SmoothPath path(points);
    std::vector<TrajectoryPoint> dense;
    for (int i = 0; i < kSamples; ++i) {
        dense.push_back(path.at(path.length() * i / (kSamples - 1)));
    }
    double minX = 1e9, maxX = -1e9, minY = 1e9, maxY = -1e9;
    for (const TrajectoryPoint& p : dense) {
        minX = std::min(minX, p.x);
        maxX = std::max(maxX, p.x);
        minY = std::min(minY, p.y);
        maxY = std::max(maxY, p.y);
    }
    const int top = 28, margin = 30;
    const double extent = std::max({maxX - minX, maxY - minY, 1e-6});
    const double scale = (size - 2.0 * margin - top) / extent;
    const double cx = 0.5 * (minX + maxX), cy = 0.5 * (minY + maxY);
    const auto pixel = [&](const TrajectoryPoint& p) {
        return cv::Point2d(size / 2.0 + (p.x - cx) * scale,
                           top + (size - top) / 2.0 - (p.y - cy) * scale);  // y up → rows down
    };
    cv::Mat image(size, size, CV_8UC3, kPaper);
    // The width the brush takes with pressure, as pale discs (relative, not to scale).
    for (const TrajectoryPoint& p : dense) {
        const int radius = static_cast<int>(std::lround(2 + 2.2 * p.pressure));
        cv::circle(image, pixel(p), radius, kWidth, cv::FILLED, cv::LINE_AA);
    }
    for (int i = 1; i < kSamples; ++i) {
        cv::line(image, pixel(dense[static_cast<std::size_t>(i - 1)]),
                 pixel(dense[static_cast<std::size_t>(i)]), kPath, 2, cv::LINE_AA);
    }
    // Arrows every tenth of the path, pointing the way the brush goes.
    for (int k = 1; k <= 9; ++k) {
        const double s = path.length() * k / 10.0;
        const cv::Point2d from = pixel(path.at(std::max(0.0, s - 0.02 * path.length())));
        const cv::Point2d to = pixel(path.at(s + 0.02 * path.length()));
        cv::arrowedLine(image, from, to, kPath, 2, cv::LINE_AA, 0, 0.9);
    }
    for (std::size_t t = 0; t < points.size(); ++t) {
        const cv::Point2d at = pixel(points[t]);
        const cv::Scalar colour =
            t == 0 ? kStart : (t + 1 == points.size() ? kEnd : cv::Scalar(90, 90, 90));
        cv::circle(image, at, 5, colour, cv::FILLED, cv::LINE_AA);
        cv::putText(image, std::to_string(t + 1), at + cv::Point2d(7, -7), cv::FONT_HERSHEY_SIMPLEX,
                    0.5, kLabel, 1, cv::LINE_AA);
    }
    cv::putText(image, title, cv::Point(8, 20), cv::FONT_HERSHEY_SIMPLEX, 0.5, kLabel, 1,
                cv::LINE_AA);
    std::vector<std::uint8_t> png;
    cv::imencode(".png", image, png);
    return png;
}

}  // namespace calligraphy
