// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "core/random.h"
#include "learning/de_problem.h"
#include "trajectory/stroke_trajectory.h"

namespace calligraphy {

/// The writing trajectory model of §3.3.1: a 3T-dimensional normal N(μ, Σ) (Eq. 12–13) over T
/// points of (x, y, pressure) with a diagonal Σ, held as standard deviations.
///
/// As a DE individual (a vector ω of 6T numbers) the layout is
///   ω[3t + 0, 1, 2]       = μ of point t's x, y, pressure   (t = 0 … T−1; Eq. 11's order)
///   ω[3T + 3t + 0, 1, 2]  = σ of point t's x, y, pressure
/// Bounds (Eq. 5, our choice where the paper is silent):
///   μ_x, μ_y ∈ [0, 1]   the stroke frame (see TrajectoryPoint; 1 = γ = 60 mm by default)
///   μ_p ∈ [0, 5]        the paper's p_z ∈ (0, 5), closed so the box is one DE can sample
///   σ_x, σ_y ∈ [0, kMaxCoordinateSpread × box]   (box: trajectoryModelBounds) 8 % of the box
///                        the class is learnt in: room for the variety of real strokes (the
///                        galleries are measured against it); what keeps a sample the stroke is
///                        the class fitness
///   σ_p ∈ [0, kMaxPressureSpread]
/// Which coordinates a model's normal lives in.
enum class TrajectoryEncoding {
    Points,  ///< the paper's: T free (x, y, pressure) points (Eq. 11–13); the paper fitness
    Path,    ///< a start, a heading, segment lengths and turns (learning/path_genome.h); the
             ///< class fitness
};
const char* trajectoryEncodingName(TrajectoryEncoding encoding);  ///< "points" / "path"
/// InputError for an unknown name.
TrajectoryEncoding trajectoryEncodingFromName(const std::string& name);

struct TrajectoryModel {
    /// The means' path and the per-point standard deviations (same units as mean). For a Path
    /// model they are derived from `genome` (its mean path; the spread its samples show).
    std::vector<TrajectoryPoint> mean;
    std::vector<TrajectoryPoint> spread;
    TrajectoryEncoding encoding = TrajectoryEncoding::Points;
    std::vector<double> genome;  ///< Path: ω itself, what samples are drawn from
};

inline constexpr double kMaxCoordinateSpread = 0.08;
inline constexpr double kMaxPressureSpread = 1.0;
inline constexpr int kDefaultTrajectoryPoints = 6;  ///< the paper's T (§4.3)

/// 6T. Throws std::invalid_argument for T < 2.
std::size_t trajectoryModelDimension(int points,
                                     TrajectoryEncoding encoding = TrajectoryEncoding::Points);
/// `box` ∈ (0, 1] shrinks the box the means may take (μ_x, μ_y ∈ [0, box]) and the coordinate
/// spreads with it: the class fitness sizes it to the class's real strokes (strokeBoxScale), so
/// no sample is larger than the class is written.
DeBounds trajectoryModelBounds(int points, double box = 1.0,
                               TrajectoryEncoding encoding = TrajectoryEncoding::Points);

/// ω ↔ model, in the layout above (Points) or path_genome.h's (Path). decode throws
/// std::invalid_argument for a size that is not 6T with T ≥ 2.
TrajectoryModel decodeTrajectoryModel(const std::vector<double>& omega,
                                      TrajectoryEncoding encoding = TrajectoryEncoding::Points);
std::vector<double> encodeTrajectoryModel(const TrajectoryModel& model);
/// What sampleTrajectory needs of ω, and no more: a path model's `mean` and `spread` are left
/// empty (its samples are drawn from the genome, and the spread is a 256-sample Monte-Carlo
/// estimate for display, which per candidate of a generation cost as much as writing it).
TrajectoryModel decodeTrajectoryModelForSampling(
    const std::vector<double>& omega, TrajectoryEncoding encoding = TrajectoryEncoding::Points);

/// One sample m ~ N(μ, diag σ²) (Eq. 13). Points: each component drawn from `random` in Eq. 11's
/// order (x₁, y₁, p₁, x₂, …); a component the normal carries outside the writable range
/// (x, y ∈ [0, 1], pressure ∈ [0, 5]) is clamped to it: the robot cannot write outside its
/// stroke box. Path: samplePathGenome.
StrokeTrajectory sampleTrajectory(const TrajectoryModel& model, PointOrder order, Random& random);

}  // namespace calligraphy
