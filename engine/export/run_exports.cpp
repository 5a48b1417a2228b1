// SPDX-License-Identifier: Apache-2.0
#include "export/run_exports.h"

#include <sstream>

#include "calibration/brush_matching.h"
#include "core/csv_number.h"
#include "core/errors.h"
#include "export/gallery_samples.h"
#include "export/program_layout.h"
#include "learning/learned_model.h"

namespace calligraphy {

namespace {

namespace fs = std::filesystem;

std::string brushNote(const std::optional<RealBrush>& brush) {
    if (!brush) {
        return "brush: the simulated default brush (no brush profile)";
    }
    std::ostringstream note;
    note << "brush: profile " << brush->name << " (width = 2*" << brush->brush.radiusGain
         << "*depth^" << brush->brush.radiusExponent
         << "); depths chosen to write the simulated brush's widths";
    return note.str();
}

WritingSetup setupFor(const std::optional<RealBrush>& brush) {
    WritingSetup setup = defaultWritingSetup();
    if (brush) {
        setup.brush = brush->brush;
    }
    return setup;
}

StrokeTrajectory forBrush(const std::optional<RealBrush>& brush, const WritingSetup& setup,
                          const StrokeTrajectory& trajectory) {
    return brush ? matchBrushWidth(trajectory, BrushModel{}, brush->brush,
                                   setup.mapping.depthPerPressure)
                 : trajectory;
}

}  // namespace

TrajectoryExport exportRunTrajectories(const fs::path& run, StrokeClass stroke,
                                       const TrajectoryChoice& choice,
                                       const std::optional<RealBrush>& brush) {
    const LearnedModel learned = readLearnedModel(run, stroke);
    std::string source;
    std::vector<StrokeTrajectory> trajectories;
    if (!choice.samples) {
        if (choice.seed) {
            throw InputError("a seed only applies to samples (--seed needs --samples N)");
        }
        source = "run " + run.string() + ", the model's mean trajectory";
        trajectories = {meanTrajectory(learned)};
    } else {
        if (*choice.samples < 1 || *choice.samples > 1000) {
            throw InputError("the number of samples must be in 1…1000 (got " +
                             std::to_string(*choice.samples) + ")");
        }
        const std::uint64_t seed = choice.seed.value_or(learned.seed);
        source = "run " + run.string() + ", " + std::to_string(*choice.samples) +
                 " samples of the model drawn as the gallery draws them, seed " +
                 std::to_string(seed);
        trajectories = galleryTrajectories(learned, *choice.samples, seed);
    }
    const WritingSetup setup = setupFor(brush);
    for (StrokeTrajectory& trajectory : trajectories) {
        trajectory = forBrush(brush, setup, trajectory);
    }
    if (brush) {
        source += "; " + brushNote(brush);
    }
    return buildTrajectoryExport(setup, stroke, trajectories, source);
}

std::string exportRunProgram(const fs::path& run, const std::vector<StrokeClass>& classes,
                             const RunProgramOptions& options) {
    if (classes.empty()) {
        throw InputError("machine program: no class to write");
    }
    if (!(options.gapMm >= 0)) {
        throw InputError("machine program: the gap between strokes must not be negative");
    }
    const WritingSetup setup = setupFor(options.brush);
    std::vector<StrokeTrajectory> trajectories;
    std::vector<std::string> labels;
    for (StrokeClass stroke : classes) {
        trajectories.push_back(
            forBrush(options.brush, setup, meanTrajectory(readLearnedModel(run, stroke))));
        const StrokeClassInfo& info = strokeClassInfo(stroke);
        labels.push_back(std::string(info.id) + " " + std::string(info.hanzi) + " (" +
                         std::string(info.english) + ")");
    }
    ProgramOptions program;
    program.dialect = options.dialect;
    program.programFromBoard = programFrame(options.dialect, setup, options.offset);
    program.workArea = options.workArea.value_or(defaultWorkArea(setup, program.programFromBoard));
    program.dip = options.dip;
    program.travelFeed = options.travelFeed;
    program.headerLines = {"written by calligraphy-studio from run " + run.string() +
                               " (each class's mean trajectory)",
                           brushNote(options.brush),
                           "layout: the strokes side by side, left to right in the order given, " +
                               formatFixed(setup.mapping.gamma, 0) + " mm boxes " +
                               formatFixed(options.gapMm, 1) + " mm apart"};
    if (options.dialect != ProgramDialect::Grbl) {
        program.headerLines.push_back("offset of the robot frame in the arm's base frame: " +
                                      formatFixed(options.offset.x(), 3) + "," +
                                      formatFixed(options.offset.y(), 3) + "," +
                                      formatFixed(options.offset.z(), 3) + " mm");
    }
    return machineProgram(sideBySideToolPaths(setup, trajectories, labels, options.gapMm), program);
}

}  // namespace calligraphy
