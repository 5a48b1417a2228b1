// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "core/gray_image.h"
#include "robot/arm_simulation.h"
#include "robot/writing_setup.h"
#include "trajectory/smooth_path.h"
#include "trajectory/stroke_trajectory.h"

namespace calligraphy {

/// The two ways the robot writes (the W(·) of the paper's Eq. 14).
enum class WriterKind {
    Kinematic,  ///< the brush tip follows the path exactly; fast, for the learning loop
    Simulated,  ///< the Bullet-simulated arm, the paper and the camera; the full path
};

const char* writerKindName(WriterKind kind);  ///< "kinematic" / "simulated"
/// Throws InputError for an unknown name.
WriterKind writerKindFromName(const std::string& name);

/// One written stroke.
struct WrittenStroke {
    /// What the evaluator scores: 28×28, white ink on black, through normalizeInkImage. All
    /// black when the stroke left no ink (every pressure 0): nothing was written.
    GrayImage scored;
    /// The full-resolution image it came from: the kinematic writer's ink canvas (white ink on
    /// black), or the simulated writer's camera photo (as seen: dark ink on light paper).
    GrayImage raw;
    bool blank = false;  ///< no ink reached the paper
    /// The ink's true-scale extent on the board (mm), from the brush geometry along the path the
    /// tip took: what the stroke measures on paper, before normalisation hides its size.
    double inkWidthMm = 0, inkHeightMm = 0;
    std::optional<TrackingError> tracking;  ///< simulated only: commanded vs simulated tip
};

/// Writes trajectories with one writing set-up. `write` is const and keeps no state between
/// calls: one writer may be used from several threads at once, and the same trajectory and
/// seed give bit-identical results.
class StrokeWriter {
  public:
    virtual ~StrokeWriter() = default;
    virtual WriterKind kind() const = 0;
    /// The set-up it writes with (brush, board, Eq. 15 mapping).
    virtual const WritingSetup& setup() const = 0;
    /// Validates the trajectory (InputError naming the bad point; see validateTrajectory) and
    /// writes it. `seed` drives the camera's sensor noise (the kinematic writer has none).
    virtual WrittenStroke write(const StrokeTrajectory& trajectory, std::uint64_t seed) const = 0;
    /// The same, along `path`, the trajectory's SmoothPath the caller already built (the
    /// learner measures the stroke's motion on it too: the spline is built once, not twice).
    /// Writers that need no more than the path use it; the default writes the trajectory.
    virtual WrittenStroke writeAlong(const StrokeTrajectory& trajectory, const SmoothPath& path,
                                     std::uint64_t seed) const {
        (void)path;
        return write(trajectory, seed);
    }
};

/// A writer of the given kind; checks the set-up first (checkWritingSetup), so every valid
/// trajectory is reachable.
std::unique_ptr<StrokeWriter> makeStrokeWriter(WriterKind kind,
                                               const WritingSetup& setup = defaultWritingSetup());

}  // namespace calligraphy
