// SPDX-License-Identifier: Apache-2.0
#include "robot/brush.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "core/errors.h"
#include "robot/stamp_raster.h"

namespace calligraphy {

namespace {

// Motion shorter than this does not turn the hairs' tail (mm).
constexpr double kDirectionTravelMm = 0.3;

struct Vec2 {
    float x, y;
};

}  // namespace

double footprintRadius(const BrushModel& brush, double depth) {
    if (!(depth > 0)) {
        return 0;
    }
    return brush.radiusGain * std::pow(std::min(depth, brush.hairLength), brush.radiusExponent);
}

double depthForRadius(const BrushModel& brush, double radius) {
    if (!(radius > 0)) {
        return 0;
    }
    const double depth = std::pow(radius / brush.radiusGain, 1.0 / brush.radiusExponent);
    return std::min(depth, brush.hairLength);
}

BrushModel brushFromProfile(const BrushProfile& profile, const BrushModel& base) {
    if (!(profile.radiusGain > 0) || !std::isfinite(profile.radiusGain)) {
        throw InputError("brush profile: the radius gain k must be a positive number (got " +
                         std::to_string(profile.radiusGain) + ")");
    }
    if (!(profile.radiusExponent > 0) || profile.radiusExponent > 3) {
        throw InputError("brush profile: the radius exponent e must be in (0, 3] (got " +
                         std::to_string(profile.radiusExponent) + ")");
    }
    BrushModel brush = base;
    brush.radiusGain = profile.radiusGain;
    brush.radiusExponent = profile.radiusExponent;
    return brush;
}

namespace {

// Direction of travel at each sample (unit, in the samples' own frame, y up): towards the
// next sample at least kDirectionTravelMm away (an in-place press takes the direction the
// brush then leaves in, and the hairs do not swing with a simulated arm's sub-millimetre
// tremor); the last known direction where the brush never moves on.
std::vector<Vec2> travelDirections(const std::vector<BrushSample>& samples) {
    const std::size_t n = samples.size();
    std::vector<Vec2> direction(n, Vec2{1, 0});
    std::size_t ahead = 0;
    Vec2 last{1, 0};
    bool known = false;
    for (std::size_t i = 0; i < n; ++i) {
        ahead = std::max(ahead, i + 1);
        auto far = [&](std::size_t j) {
            return std::hypot(samples[j].x - samples[i].x, samples[j].y - samples[i].y) >
                   kDirectionTravelMm;
        };
        while (ahead < n && !far(ahead)) {
            ++ahead;
        }
        if (ahead < n) {
            const double dx = samples[ahead].x - samples[i].x, dy = samples[ahead].y - samples[i].y;
            const double length = std::hypot(dx, dy);
            last = {static_cast<float>(dx / length), static_cast<float>(dy / length)};
            known = true;
        }
        direction[i] = last;
    }
    if (!known) {
        std::fill(direction.begin(), direction.end(), Vec2{1, 0});
    }
    return direction;
}

}  // namespace

BrushPath::BrushPath(std::vector<BrushSample> samples, const BrushModel& brush)
    : samples_(std::move(samples)), brush_(brush) {
    const std::vector<Vec2> direction = travelDirections(samples_);
    radius_.resize(samples_.size());
    directionX_.resize(samples_.size());
    directionY_.resize(samples_.size());
    for (std::size_t i = 0; i < samples_.size(); ++i) {
        radius_[i] = footprintRadius(brush_, samples_[i].depth);
        directionX_[i] = direction[i].x;
        directionY_[i] = direction[i].y;
    }
}

InkBounds BrushPath::inkBounds() const {
    InkBounds bounds;
    for (std::size_t i = 0; i < samples_.size(); ++i) {
        if (!(samples_[i].depth > 0)) {
            continue;
        }
        const double radius = radius_[i];
        const double tail = brush_.tailLength * radius, tailRadius = brush_.tailRadius * radius;
        const double tipX = samples_[i].x - tail * directionX_[i];
        const double tipY = samples_[i].y - tail * directionY_[i];
        bounds.left = std::min({bounds.left, samples_[i].x - radius, tipX - tailRadius});
        bounds.right = std::max({bounds.right, samples_[i].x + radius, tipX + tailRadius});
        bounds.bottom = std::min({bounds.bottom, samples_[i].y - radius, tipY - tailRadius});
        bounds.top = std::max({bounds.top, samples_[i].y + radius, tipY + tailRadius});
    }
    return bounds;
}

void stampBrushPath(GrayImage& canvas, const CanvasFrame& frame,
                    const std::vector<BrushSample>& samples, const BrushModel& brush) {
    BrushPath(samples, brush).stamp(canvas, frame);
}

void BrushPath::stamp(GrayImage& canvas, const CanvasFrame& frame) const {
    const std::vector<BrushSample>& samples = samples_;
    const std::size_t n = samples.size();
    if (n == 0 || canvas.empty()) {
        return;
    }
    const double ppm = frame.pixelsPerMm;
    const StampKernel kernel = fastestStampKernel();
    auto makeStamp = [&](std::size_t i) {
        const PixelPoint pixel{static_cast<float>((samples[i].x - frame.left) * ppm),
                               static_cast<float>((frame.top - samples[i].y) * ppm)};
        const float radius = static_cast<float>(radius_[i] * ppm);
        const float tail = static_cast<float>(brush_.tailLength) * radius;
        // Rows run down the canvas: the direction's y flips.
        return BrushStamp{
            pixel, radius,
            PixelPoint{pixel.x - tail * directionX_[i], pixel.y + tail * directionY_[i]},
            static_cast<float>(brush_.tailRadius) * radius};
    };

    bool inContact = false;
    BrushStamp previous{};
    for (std::size_t i = 0; i < n; ++i) {
        if (!(samples[i].depth > 0)) {
            inContact = false;
            continue;
        }
        const BrushStamp stamp = makeStamp(i);
        const bool lastOfRun = i + 1 == n || !(samples[i + 1].depth > 0);
        if (!inContact) {
            drawStamp(canvas, nullptr, stamp, kernel);
            previous = stamp;
            inContact = true;
            continue;
        }
        const float moved =
            std::hypot(stamp.centre.x - previous.centre.x, stamp.centre.y - previous.centre.y);
        const float grew = std::abs(stamp.radius - previous.radius);
        // The belly is swept exactly between stamps, so spacing only samples the tails: every
        // 0.75 radius, at least every pixel and at most every 3 px.
        const float spacing = std::clamp(0.75f * stamp.radius, 1.0f, 3.0f);
        if (moved >= spacing || grew >= 0.5f || lastOfRun) {
            drawStamp(canvas, &previous, stamp, kernel);
            previous = stamp;
        }
    }
}

}  // namespace calligraphy
