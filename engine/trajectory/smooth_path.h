// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <vector>

#include "trajectory/stroke_trajectory.h"

namespace calligraphy {

/// A smooth stroke through the sampled points: a centripetal Catmull-Rom spline (α = 1/2;
/// Yuksel, Schaefer & Keyser 2011), chosen because it passes through every point, never forms
/// cusps or self-intersections inside a segment, and needs no tuning — what a sparse T = 6
/// sample needs. Pressure is interpolated with the same parameter as (x, y) and clamped to
/// [0, 5]. The end segments use mirrored phantom points (P₋₁ = 2P₀ − P₁), so the stroke leaves
/// its first and last point heading towards its neighbour.
///
/// Frame and units: the stroke frame of TrajectoryPoint; arc length is measured in (x, y).
class SmoothPath {
  public:
    /// `points` in writing order (orderedPoints); at least 2, validated (validateTrajectory).
    /// The spline is tabulated with `samplesPerSegment` points per segment and read back by
    /// linear interpolation in arc length (32 keep the chord error below 1e-4 of the box).
    explicit SmoothPath(const std::vector<TrajectoryPoint>& points, int samplesPerSegment = 32);

    /// Arc length in stroke units.
    double length() const { return arcLength_.back(); }

    /// The point at arc length s ∈ [0, length()] (clamped).
    TrajectoryPoint at(double s) const;

    /// The unit tangent (x, y) at arc length s.
    void tangentAt(double s, double& dx, double& dy) const;

    /// The tabulated points (first = the first sample point, last = the last).
    const std::vector<TrajectoryPoint>& table() const { return table_; }

  private:
    std::size_t segmentIndex(double s) const;

    std::vector<TrajectoryPoint> table_;
    std::vector<double> arcLength_;
};

}  // namespace calligraphy
