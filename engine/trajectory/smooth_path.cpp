// SPDX-License-Identifier: Apache-2.0
#include "trajectory/smooth_path.h"

#include <algorithm>
#include <cmath>

#include "core/errors.h"

namespace calligraphy {

namespace {

struct P3 {
    double x, y, p;
};

P3 operator+(P3 a, P3 b) {
    return {a.x + b.x, a.y + b.y, a.p + b.p};
}
P3 operator*(double k, P3 a) {
    return {k * a.x, k * a.y, k * a.p};
}

// Knot spacing of the centripetal parametrisation: |ΔP|^(1/2) in (x, y). The floor keeps
// coincident neighbours (allowed: a brush may press in place) from a zero interval.
double knotStep(const P3& a, const P3& b) {
    return std::sqrt(std::max(std::hypot(b.x - a.x, b.y - a.y), 1e-9));
}

// Barry–Goldman pyramidal evaluation of the Catmull-Rom segment P1→P2 at t ∈ [t1, t2].
P3 catmullRom(const P3 (&p)[4], const double (&t)[4], double u) {
    auto lerp = [](const P3& a, const P3& b, double ta, double tb, double x) {
        return ((tb - x) / (tb - ta)) * a + ((x - ta) / (tb - ta)) * b;
    };
    const P3 a1 = lerp(p[0], p[1], t[0], t[1], u);
    const P3 a2 = lerp(p[1], p[2], t[1], t[2], u);
    const P3 a3 = lerp(p[2], p[3], t[2], t[3], u);
    const P3 b1 = lerp(a1, a2, t[0], t[2], u);
    const P3 b2 = lerp(a2, a3, t[1], t[3], u);
    return lerp(b1, b2, t[1], t[2], u);
}

}  // namespace

SmoothPath::SmoothPath(const std::vector<TrajectoryPoint>& points, int samplesPerSegment) {
    if (points.size() < 2 || samplesPerSegment < 1) {
        throw InputError("smooth path: needs at least 2 points and 1 sample per segment");
    }
    std::vector<P3> control;
    control.reserve(points.size() + 2);
    const auto toP3 = [](const TrajectoryPoint& q) { return P3{q.x, q.y, q.pressure}; };
    const std::size_t n = points.size();
    control.push_back(2.0 * toP3(points[0]) + (-1.0) * toP3(points[1]));
    for (const TrajectoryPoint& point : points) {
        control.push_back(toP3(point));
    }
    control.push_back(2.0 * toP3(points[n - 1]) + (-1.0) * toP3(points[n - 2]));

    table_.reserve((n - 1) * static_cast<std::size_t>(samplesPerSegment) + 1);
    for (std::size_t segment = 0; segment + 1 < n; ++segment) {
        const P3 p[4] = {control[segment], control[segment + 1], control[segment + 2],
                         control[segment + 3]};
        double t[4] = {0, 0, 0, 0};
        for (int k = 1; k < 4; ++k) {
            t[k] = t[k - 1] + knotStep(p[k - 1], p[k]);
        }
        for (int k = 0; k < samplesPerSegment; ++k) {
            const double u = t[1] + (t[2] - t[1]) * k / samplesPerSegment;
            const P3 q = catmullRom(p, t, u);
            table_.push_back({q.x, q.y, std::clamp(q.p, 0.0, kMaxPressure)});
        }
    }
    table_.push_back(points.back());

    arcLength_.resize(table_.size());
    arcLength_[0] = 0;
    for (std::size_t i = 1; i < table_.size(); ++i) {
        arcLength_[i] = arcLength_[i - 1] +
                        std::hypot(table_[i].x - table_[i - 1].x, table_[i].y - table_[i - 1].y);
    }
}

std::size_t SmoothPath::segmentIndex(double s) const {
    // The table segment [i, i+1] holding s; segments of zero length are skipped by upper_bound.
    const auto it = std::upper_bound(arcLength_.begin(), arcLength_.end(), s);
    const auto index = static_cast<std::size_t>(std::max<std::ptrdiff_t>(
        0, std::min<std::ptrdiff_t>(it - arcLength_.begin() - 1,
                                    static_cast<std::ptrdiff_t>(arcLength_.size()) - 2)));
    return index;
}

TrajectoryPoint SmoothPath::at(double s) const {
    s = std::clamp(s, 0.0, length());
    const std::size_t i = segmentIndex(s);
    const double span = arcLength_[i + 1] - arcLength_[i];
    const double f = span > 0 ? (s - arcLength_[i]) / span : 0.0;
    const TrajectoryPoint& a = table_[i];
    const TrajectoryPoint& b = table_[i + 1];
    return {a.x + f * (b.x - a.x), a.y + f * (b.y - a.y),
            a.pressure + f * (b.pressure - a.pressure)};
}

void SmoothPath::tangentAt(double s, double& dx, double& dy) const {
    s = std::clamp(s, 0.0, length());
    std::size_t i = segmentIndex(s);
    // Step over zero-length table segments (coincident points) to a real direction.
    while (i + 2 < table_.size() && arcLength_[i + 1] - arcLength_[i] <= 0) {
        ++i;
    }
    const double span = arcLength_[i + 1] - arcLength_[i];
    if (span <= 0) {
        dx = 1;
        dy = 0;
        return;
    }
    dx = (table_[i + 1].x - table_[i].x) / span;
    dy = (table_[i + 1].y - table_[i].y) / span;
}

}  // namespace calligraphy
