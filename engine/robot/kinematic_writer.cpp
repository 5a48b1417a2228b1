#include "robot/kinematic_writer.h"

#include <algorithm>
#include <cmath>

#include "robot/brush.h"
#include "strokes/normalization.h"
#include "trajectory/smooth_path.h"

namespace calligraphy {

namespace {

// Stamps per canvas pixel of travel along the path (the brush itself re-stamps at 1 px).
constexpr double kSamplesPerPixel = 1.25;
// Canvas pixels left around the ink for the anti-aliasing ramp.
constexpr double kMarginPixels = 2;

}  // namespace

KinematicWriter::KinematicWriter(const WritingSetup& setup) : setup_(setup) {
    checkWritingSetup(setup_);
}

WrittenStroke KinematicWriter::write(const StrokeTrajectory& trajectory, std::uint64_t) const {
    validateTrajectory(trajectory);
    const SmoothPath path(orderedPoints(trajectory));
    const StrokeToBoard& mapping = setup_.mapping;
    const BrushModel& brush = setup_.brush;

    // Frame the stroke: the path's bounds grown by the largest footprint (belly or tail).
    double minX = 1e300, maxX = -1e300, minY = 1e300, maxY = -1e300, maxPressure = 0;
    for (const TrajectoryPoint& point : path.table()) {
        minX = std::min(minX, point.x);
        maxX = std::max(maxX, point.x);
        minY = std::min(minY, point.y);
        maxY = std::max(maxY, point.y);
        maxPressure = std::max(maxPressure, point.pressure);
    }
    const double reach = footprintRadius(brush, mapping.depthPerPressure * maxPressure) *
                         std::max(1.0, brush.tailLength + brush.tailRadius);
    const double left = mapping.originX + mapping.gamma * minX - reach;
    const double right = mapping.originX + mapping.gamma * maxX + reach;
    const double bottom = mapping.originY + mapping.gamma * minY - reach;
    const double top = mapping.originY + mapping.gamma * maxY + reach;
    const double extent = std::max({right - left, top - bottom, 1e-3});
    CanvasFrame frame;
    frame.pixelsPerMm = (kKinematicCanvasPixels - 2 * kMarginPixels) / extent;
    frame.left = left - kMarginPixels / frame.pixelsPerMm;
    frame.top = top + kMarginPixels / frame.pixelsPerMm;
    const int width =
        static_cast<int>(std::ceil((right - left) * frame.pixelsPerMm + 2 * kMarginPixels));
    const int height =
        static_cast<int>(std::ceil((top - bottom) * frame.pixelsPerMm + 2 * kMarginPixels));

    const double lengthPixels = path.length() * mapping.gamma * frame.pixelsPerMm;
    const std::size_t count =
        static_cast<std::size_t>(std::ceil(lengthPixels * kSamplesPerPixel)) + 1;
    std::vector<BrushSample> samples(count);
    for (std::size_t i = 0; i < count; ++i) {
        const TrajectoryPoint point =
            path.at(path.length() * static_cast<double>(i) / static_cast<double>(count - 1));
        const Eigen::Vector3d board = boardPoint(mapping, point);
        samples[i] = {board.x(), board.y(), -board.z()};
    }

    WrittenStroke result;
    result.raw = GrayImage(width, height, 0.0f);
    stampBrushPath(result.raw, frame, samples, brush);
    const NormalizationSpec spec;
    const bool inked = std::any_of(result.raw.pixels.begin(), result.raw.pixels.end(),
                                   [&](float value) { return value > spec.inkThreshold; });
    if (!inked) {
        result.blank = true;
        result.scored = GrayImage(spec.frameSize, spec.frameSize, 0.0f);
        return result;
    }
    result.scored = normalizeInkImage(result.raw, spec);
    return result;
}

}  // namespace calligraphy
