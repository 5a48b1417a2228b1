// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "export/trajectory_export.h"
#include "machine/machine_program.h"
#include "robot/brush.h"
#include "strokes/stroke_class.h"

namespace calligraphy {

/// A real brush to write with instead of the simulated one (`--brush`): the learned pressures
/// are re-expressed so that it writes the simulated widths (matchBrushWidth).
struct RealBrush {
    BrushModel brush;
    std::string name;  ///< for the files' comments, e.g. the profile's path
};

/// Which trajectories of a run's class to export: the model's mean, or `samples` of it drawn as
/// the gallery draws them with `seed` (default: the run's, so sample i is gallery image i).
struct TrajectoryChoice {
    std::optional<int> samples;
    std::optional<std::uint64_t> seed;
};

/// `export trajectory` / `export joints`: the class's model from RUN (readLearnedModel's
/// errors), the chosen trajectories, planned with the default set-up (or the real brush).
/// InputError for a seed without samples, or samples outside 1…1000.
TrajectoryExport exportRunTrajectories(const std::filesystem::path& run, StrokeClass stroke,
                                       const TrajectoryChoice& choice,
                                       const std::optional<RealBrush>& brush = std::nullopt);

struct RunProgramOptions {
    ProgramDialect dialect = ProgramDialect::Grbl;
    std::optional<WorkArea> workArea;  ///< default: defaultWorkArea (the board's sheet)
    InkDip dip;
    double travelFeed = 3000;                          ///< mm/min
    double gapMm = 10;                                 ///< between side-by-side stroke boxes
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();  ///< uarm/dobot: see programFrame
    std::optional<RealBrush> brush;
};

/// `export program`: each class's mean trajectory, side by side in the order given, as a
/// program in the dialect (machineProgram's work-area check and errors).
std::string exportRunProgram(const std::filesystem::path& run,
                             const std::vector<StrokeClass>& classes,
                             const RunProgramOptions& options);

}  // namespace calligraphy
