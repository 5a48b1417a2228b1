#include "robot/brush.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "core/errors.h"

namespace calligraphy {

namespace {

// Motion shorter than this does not turn the hairs' tail (mm).
constexpr double kDirectionTravelMm = 0.3;

struct Vec2 {
    float x, y;
};

// The uneven capsule: the union of the discs whose radius varies linearly from ra at a to rb
// at b. Signed distance by Quílez's closed form, with everything that does not depend on the
// pixel computed once per capsule (the stamping loop evaluates millions of pixels).
class UnevenCapsule {
  public:
    UnevenCapsule(Vec2 a, Vec2 b, float ra, float rb) : a_(a), ra_(ra), rb_(rb) {
        ab_ = {b.x - a.x, b.y - a.y};
        h_ = ab_.x * ab_.x + ab_.y * ab_.y;
        middleX_ = 0.5f * (a.x + b.x);
        middleY_ = 0.5f * (a.y + b.y);
        const float reach = 0.5f * std::sqrt(h_) + std::max(ra, rb) + 0.5f;
        reachSquared_ = reach * reach * 1.0001f + 1e-4f;  // rounding of the test's own terms
        const float dr = ra - rb;
        // One disc holds the other (or both are at one place): the bigger disc is the shape.
        nested_ = h_ <= dr * dr;
        if (nested_) {
            if (rb > ra) {
                a_ = b;
                ra_ = rb;
            }
            return;
        }
        inverseH_ = 1 / h_;
        cx_ = std::sqrt(h_ - dr * dr);
        cy_ = dr;
    }

    /// False only where the capsule is surely more than half a pixel away (no coverage): the
    /// disc about the segment's middle that holds it, grown by the anti-aliasing half pixel.
    /// Three multiply-adds instead of a square root and the branches of distance().
    bool mayCover(float px, float py) const {
        const float dx = px - middleX_, dy = py - middleY_;
        return dx * dx + dy * dy <= reachSquared_;
    }

    float distance(float px, float py) const {
        px -= a_.x;
        py -= a_.y;
        if (nested_) {
            return std::sqrt(px * px + py * py) - ra_;
        }
        const float qx = std::abs(px * ab_.y - py * ab_.x) * inverseH_;
        const float qy = (px * ab_.x + py * ab_.y) * inverseH_;
        const float k = cx_ * qy - cy_ * qx;
        if (k < 0) {
            return std::sqrt(h_ * (qx * qx + qy * qy)) - ra_;
        }
        if (k > cx_) {
            return std::sqrt(h_ * (qx * qx + qy * qy + 1 - 2 * qy)) - rb_;
        }
        return cx_ * qx + cy_ * qy - ra_;
    }

  private:
    Vec2 a_;
    Vec2 ab_{0, 0};
    float ra_, rb_;
    float h_ = 0, inverseH_ = 0, cx_ = 0, cy_ = 0;
    float middleX_ = 0, middleY_ = 0, reachSquared_ = 0;
    bool nested_ = false;
};

struct Stamp {
    Vec2 centre;   // pixels
    float radius;  // pixels
    Vec2 tailTip;  // pixels
    float tailRadius;
};

// Rasterises the belly swept from `from` to `to` and the tail of `to` into the canvas.
void drawStamp(GrayImage& canvas, const Stamp* from, const Stamp& to) {
    float minX = std::min(to.centre.x - to.radius, to.tailTip.x - to.tailRadius);
    float maxX = std::max(to.centre.x + to.radius, to.tailTip.x + to.tailRadius);
    float minY = std::min(to.centre.y - to.radius, to.tailTip.y - to.tailRadius);
    float maxY = std::max(to.centre.y + to.radius, to.tailTip.y + to.tailRadius);
    if (from != nullptr) {
        minX = std::min(minX, from->centre.x - from->radius);
        maxX = std::max(maxX, from->centre.x + from->radius);
        minY = std::min(minY, from->centre.y - from->radius);
        maxY = std::max(maxY, from->centre.y + from->radius);
    }
    // One pixel of anti-aliasing ramp each side.
    const int x0 = std::max(0, static_cast<int>(std::floor(minX - 1)));
    const int x1 = std::min(canvas.width - 1, static_cast<int>(std::ceil(maxX + 1)));
    const int y0 = std::max(0, static_cast<int>(std::floor(minY - 1)));
    const int y1 = std::min(canvas.height - 1, static_cast<int>(std::ceil(maxY + 1)));
    const UnevenCapsule tail(to.centre, to.tailTip, to.radius, to.tailRadius);
    const UnevenCapsule sweep =
        from != nullptr ? UnevenCapsule(from->centre, to.centre, from->radius, to.radius) : tail;
    for (int y = y0; y <= y1; ++y) {
        float* row = canvas.pixels.data() + static_cast<std::size_t>(y) * canvas.width;
        const float py = y + 0.5f;
        for (int x = x0; x <= x1; ++x) {
            if (row[x] >= 1.0f) {
                continue;  // already full ink: nothing to add (most of a dense stroke's inside)
            }
            const float px = x + 0.5f;
            const bool nearSweep = sweep.mayCover(px, py);
            const bool nearTail = from != nullptr && tail.mayCover(px, py);
            if (!nearSweep && !nearTail) {
                continue;
            }
            float distance = nearSweep ? sweep.distance(px, py) : 1.0f;
            if (distance > -0.5f && nearTail) {
                distance = std::min(distance, tail.distance(px, py));
            }
            const float coverage = std::clamp(0.5f - distance, 0.0f, 1.0f);
            row[x] = std::max(row[x], coverage);
        }
    }
}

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
    auto makeStamp = [&](std::size_t i) {
        const Vec2 pixel{static_cast<float>((samples[i].x - frame.left) * ppm),
                         static_cast<float>((frame.top - samples[i].y) * ppm)};
        const float radius = static_cast<float>(radius_[i] * ppm);
        const float tail = static_cast<float>(brush_.tailLength) * radius;
        // Rows run down the canvas: the direction's y flips.
        return Stamp{pixel, radius,
                     Vec2{pixel.x - tail * directionX_[i], pixel.y + tail * directionY_[i]},
                     static_cast<float>(brush_.tailRadius) * radius};
    };

    bool inContact = false;
    Stamp previous{};
    for (std::size_t i = 0; i < n; ++i) {
        if (!(samples[i].depth > 0)) {
            inContact = false;
            continue;
        }
        const Stamp stamp = makeStamp(i);
        const bool lastOfRun = i + 1 == n || !(samples[i + 1].depth > 0);
        if (!inContact) {
            drawStamp(canvas, nullptr, stamp);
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
            drawStamp(canvas, &previous, stamp);
            previous = stamp;
        }
    }
}

}  // namespace calligraphy
