// SPDX-License-Identifier: Apache-2.0
// `--batch write`: one trajectory file written by the robot (kinematic or simulated) to the
// 28×28 image the evaluator scores.

#include <iostream>
#include <optional>
#include <sstream>

#include "batch/batch_command.h"
#include "batch/batch_main.h"
#include "batch/command_line.h"
#include "batch/common_options.h"
#include "calibration/brush_profile_file.h"
#include "core/atomic_file.h"
#include "core/errors.h"
#include "io/image_file.h"
#include "robot/stroke_writer.h"
#include "trajectory/trajectory_json.h"

namespace calligraphy::batch {

namespace {

int writeStroke(const std::vector<std::string>& arguments) {
    const std::vector<OptionSpec> specs{
        {"--trajectory", "FILE", "the trajectory (JSON; format in docs/robot.md)"},
        {"--writer", "KIND",
         "kinematic (default: exact tip, fast) or simulated (Bullet arm, "
         "paper and camera)"},
        {"--out", "FILE.png", "the 28×28 image as scored (white ink on black)"},
        {"--raw-out", "FILE.png",
         "also the full-resolution image: the ink canvas (kinematic) or the camera photo "
         "(simulated)"},
        {"--order", "ORDER",
         "override the file's point order: sorted-xy (the paper's) or "
         "as-given"},
        {"--seed", "N", "seed of the camera's sensor noise (default 1)"},
        {"--brush", "BRUSH.json",
         "write with a calibrated brush profile (`calibrate measure`) instead of the default "
         "brush"},
    };
    const std::optional<ParsedOptions> parsed = parseCommandLine(
        arguments, specs,
        {"write",
         "--trajectory FILE --out FILE.png [--writer kinematic|simulated] [--raw-out FILE.png] "
         "[--order sorted-xy|as-given] [--seed N] [--brush BRUSH.json]",
         "Writes one stroke trajectory with the robot and saves what the evaluator scores. The "
         "simulated writer also prints the brush tip's tracking error (RMS and maximum, mm)."});
    if (!parsed) {
        return kExitSuccess;
    }
    const ParsedOptions& options = *parsed;
    StrokeTrajectory trajectory = readTrajectoryFile(options.required("--trajectory"));
    if (options.has("--order")) {
        trajectory.order = pointOrderFromName(options.required("--order"));
    }
    const WriterKind kind = writerKindFromName(options.value("--writer", "kinematic"));
    const auto seed = static_cast<std::uint64_t>(options.integer("--seed", 1, 0, 1L << 62));
    const std::string out = options.required("--out");
    checkWritableFile(out, "write --out");
    WritingSetup setup = defaultWritingSetup();
    if (options.has("--brush")) {
        setup.brush = readBrushProfileFile(options.required("--brush"));
    }
    const auto writer = makeStrokeWriter(kind, setup);
    const WrittenStroke stroke = writer->write(trajectory, seed);
    writePngFile(stroke.scored, out);
    if (options.has("--raw-out")) {
        writePngFile(stroke.raw, options.required("--raw-out"));
    }
    std::ostringstream report;
    report << "wrote " << out << " (" << writerKindName(kind) << " writer, "
           << trajectory.points.size() << " points, " << pointOrderName(trajectory.order)
           << (stroke.blank ? ", blank: no ink reached the paper" : "") << ")\n";
    if (stroke.tracking) {
        report.precision(4);
        report << "tracking error: rms " << stroke.tracking->rms << " mm, max "
               << stroke.tracking->max << " mm over " << stroke.tracking->samples << " samples\n";
    }
    std::cout << report.str();
    return kExitSuccess;
}

}  // namespace

std::vector<BatchCommand> robotCommands() {
    return {{"write", "writes a trajectory file with the robot (kinematic or simulated) to a PNG",
             writeStroke}};
}

}  // namespace calligraphy::batch
