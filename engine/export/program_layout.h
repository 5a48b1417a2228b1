// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <string>
#include <vector>

#include "machine/machine_program.h"
#include "robot/writing_setup.h"
#include "trajectory/stroke_trajectory.h"

namespace calligraphy {

/// Several strokes in one program, side by side: stroke k's box is the set-up's stroke box
/// moved k·(γ + gapMm) along board x (to the page's right), each timed as the writers time it
/// (TimedPath). Trajectories are validated (InputError naming the bad point).
std::vector<ToolPath> sideBySideToolPaths(const WritingSetup& setup,
                                          const std::vector<StrokeTrajectory>& trajectories,
                                          const std::vector<std::string>& labels, double gapMm);

/// The program frame of a dialect: GRBL writes in the board frame; the arms in their base frame,
/// taken as the robot frame (base axis, paper height; x forward, y left, z up) moved by
/// `offset` (where the robot frame's origin lies in the machine's own base frame, mm).
Eigen::Isometry3d programFrame(ProgramDialect dialect, const WritingSetup& setup,
                               const Eigen::Vector3d& offset);

/// The default work area: the board's sheet in the program frame, from full depth
/// (5·κ mm) + 1 mm below the paper to hover height + 10 mm above it.
WorkArea defaultWorkArea(const WritingSetup& setup, const Eigen::Isometry3d& programFromBoard);

}  // namespace calligraphy
