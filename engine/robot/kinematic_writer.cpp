// SPDX-License-Identifier: Apache-2.0
#include "robot/kinematic_writer.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "core/errors.h"
#include "robot/brush.h"
#include "strokes/normalization.h"
#include "trajectory/smooth_path.h"

namespace calligraphy {

namespace {

// Stamps per canvas pixel of travel along the path (the brush itself re-stamps at 1 px).
constexpr double kSamplesPerPixel = 1.25;

// The mean of each factor×factor block: the supersampled canvas down to the scored image.
// `Factor` > 0 fixes the factor at compile time (the default supersampling, 2, was 1.7 % of a
// generation with the factor a variable: its inner loop scalar and unrolled by nothing);
// the same sums in the same order either way.
template <int Factor = 0>
GrayImage averageBlocks(const GrayImage& canvas, int variableFactor) {
    const int factor = Factor > 0 ? Factor : variableFactor;
    GrayImage result(canvas.width / factor, canvas.height / factor, 0.0f);
    const float weight = 1.0f / static_cast<float>(factor * factor);
    for (int y = 0; y < result.height; ++y) {
        float* out = result.pixels.data() + static_cast<std::size_t>(y) * result.width;
        for (int dy = 0; dy < factor; ++dy) {
            const float* row =
                canvas.pixels.data() + static_cast<std::size_t>(y * factor + dy) * canvas.width;
            for (int x = 0; x < result.width; ++x) {
                float sum = 0;
                for (int dx = 0; dx < factor; ++dx) {
                    sum += row[x * factor + dx];
                }
                out[x] += weight * sum;
            }
        }
    }
    return result;
}

}  // namespace

KinematicWriter::KinematicWriter(const WritingSetup& setup, int supersampling)
    : setup_(setup), supersampling_(supersampling) {
    if (supersampling < 1 || supersampling > 16) {
        throw InputError("kinematic writer: the supersampling must be 1 to 16 (got " +
                         std::to_string(supersampling) + ")");
    }
    checkWritingSetup(setup_);
}

WrittenStroke KinematicWriter::write(const StrokeTrajectory& trajectory, std::uint64_t) const {
    validateTrajectory(trajectory);
    return writePath(SmoothPath(orderedPoints(trajectory)));
}

WrittenStroke KinematicWriter::writeAlong(const StrokeTrajectory& trajectory,
                                          const SmoothPath& path, std::uint64_t) const {
    validateTrajectory(trajectory);
    return writePath(path);
}

WrittenStroke KinematicWriter::writePath(const SmoothPath& path) const {
    const StrokeToBoard& mapping = setup_.mapping;
    const BrushModel& brush = setup_.brush;
    const NormalizationSpec spec;
    const int k = supersampling_;

    // The sampling density along the path needs the scale only roughly: from the path's
    // bounds grown by the largest footprint (belly or tail).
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
    const double roughExtent =
        std::max({mapping.gamma * std::max(maxX - minX, maxY - minY) + 2 * reach, 1e-3});
    const double roughPixelsPerMm = k * spec.longerSide / roughExtent;
    const double lengthPixels = path.length() * mapping.gamma * roughPixelsPerMm;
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
    const BrushPath brushPath(std::move(samples), brush);
    const InkBounds ink = brushPath.inkBounds();
    if (ink.empty()) {
        result.blank = true;
        result.scored = GrayImage(spec.frameSize, spec.frameSize, 0.0f);
        result.raw = GrayImage(k * spec.frameSize, k * spec.frameSize, 0.0f);
        return result;
    }
    // Frame the ink exactly as normalizeInkImage frames a picture (longer side to 24 px, the
    // shorter in proportion, the box at the same whole-pixel offset in the 28×28 frame), but
    // from the ink's true extent: cropping a picture to its inked pixels rounds the extent to
    // whole pixels, which on a small canvas shrinks the stroke by a pixel or more.
    const double longer = std::max({ink.width(), ink.height(), 1e-6});
    const auto scaledSide = [&](double side) {
        return std::clamp(static_cast<int>(std::lround(side / longer * spec.longerSide)), 1,
                          spec.longerSide);
    };
    const int boxWidth = scaledSide(ink.width()), boxHeight = scaledSide(ink.height());
    const double centreX = (spec.frameSize - boxWidth) / 2 + 0.5 * boxWidth;
    const double centreY = (spec.frameSize - boxHeight) / 2 + 0.5 * boxHeight;
    result.inkWidthMm = ink.width();
    result.inkHeightMm = ink.height();
    CanvasFrame frame;
    frame.pixelsPerMm = k * spec.longerSide / longer;
    frame.left = 0.5 * (ink.left + ink.right) - k * centreX / frame.pixelsPerMm;
    frame.top = 0.5 * (ink.bottom + ink.top) + k * centreY / frame.pixelsPerMm;
    result.raw = GrayImage(k * spec.frameSize, k * spec.frameSize, 0.0f);
    brushPath.stamp(result.raw, frame);
    result.scored = k == 2 ? averageBlocks<2>(result.raw, k) : averageBlocks(result.raw, k);
    return result;
}

}  // namespace calligraphy
