// SPDX-License-Identifier: Apache-2.0
// `--batch export gallery|trajectory|joints|program`: what users take away from a run
// (docs/exports.md). `export video` lives with the renderer (render_commands.cpp).

#include <filesystem>
#include <iostream>
#include <optional>

#include "batch/batch_command.h"
#include "batch/batch_main.h"
#include "batch/command_line.h"
#include "batch/common_options.h"
#include "batch/program_options.h"
#include "calibration/brush_profile_file.h"
#include "core/atomic_file.h"
#include "core/csv_number.h"
#include "core/errors.h"
#include "export/gallery_sheet.h"
#include "export/run_exports.h"
#include "export/trajectory_export.h"
#include "learning/learned_model.h"

namespace calligraphy::batch {

namespace {

namespace fs = std::filesystem;

const OptionSpec kRunOption{"--run", "RUN",
                            "the run folder `learn` wrote (RUN/<class>/model.json)"};
const OptionSpec kBrushOption{
    "--brush", "BRUSH.json",
    "a calibrated brush profile (`calibrate measure`): pressures are turned into the depths at "
    "which this brush writes the widths the simulated brush wrote"};

std::string lowerExtension(const fs::path& path) {
    std::string ext = path.extension().string();
    for (char& c : ext) {
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }
    return ext;
}

// --brush BRUSH.json: the calibrated brush to write with.
std::optional<RealBrush> realBrush(const ParsedOptions& options) {
    if (!options.has("--brush")) {
        return std::nullopt;
    }
    const std::string path = options.required("--brush");
    return RealBrush{readBrushProfileFile(path), path};
}

int exportGallery(const std::vector<std::string>& arguments) {
    const std::vector<OptionSpec> specs{
        kRunOption,
        {"--class", "ID", "a class to include (repeatable; default: every class the run has)",
         true},
        {"--out", "FILE", "the sheet: FILE.png, FILE.svg or FILE.pdf (one page per class)"},
    };
    const std::optional<ParsedOptions> parsed = parseCommandLine(
        arguments, specs,
        {"export gallery", "--run RUN [--class ID]... --out FILE.png|FILE.svg|FILE.pdf",
         "A contact sheet of the run's galleries (Fig. 10): per class its Chinese and English "
         "names, seed and settings, and the 25 gallery samples re-sampled from the learned "
         "model with the run's seed and stamped at full resolution."});
    if (!parsed) {
        return kExitSuccess;
    }
    const ParsedOptions& options = *parsed;
    const fs::path run = options.required("--run");
    const fs::path out = options.required("--out");
    checkWritableFile(out, "export gallery --out");
    std::vector<StrokeClass> classes;
    if (options.has("--class")) {
        classes = chooseClasses(options);
    } else {
        if (!fs::is_directory(run)) {
            throw InputError("run folder " + run.string() + " does not exist");
        }
        for (const StrokeClassInfo& info : strokeTypeTable()) {
            if (fs::exists(learnedModelPath(run, info.stroke))) {
                classes.push_back(info.stroke);
            }
        }
        if (classes.empty()) {
            throw InputError("run " + run.string() +
                             " has no learned model for any class (run `learn` first)");
        }
    }
    writeGallerySheet(run, classes, out);
    std::cout << "wrote " << out.string() << " (" << classes.size() << " class"
              << (classes.size() == 1 ? "" : "es") << ")\n";
    return kExitSuccess;
}

const std::vector<OptionSpec>& trajectorySpecs() {
    static const std::vector<OptionSpec> specs{
        kRunOption,
        {"--class", "ID", "the class"},
        {"--out", "FILE", "FILE.csv or FILE.json (layouts in docs/exports.md)"},
        {"--samples", "N", "N samples of the model instead of its mean trajectory"},
        {"--seed", "S", "seed of the samples (default: the run's, i.e. the gallery's samples)"},
        kBrushOption,
    };
    return specs;
}

TrajectoryExport buildExport(const ParsedOptions& options) {
    TrajectoryChoice choice;
    if (options.has("--samples")) {
        choice.samples = static_cast<int>(options.integer("--samples", 1, 1, 1000));
    }
    if (options.has("--seed")) {
        choice.seed = static_cast<std::uint64_t>(options.integer("--seed", 0, 0, 1L << 62));
    }
    return exportRunTrajectories(options.required("--run"),
                                 parseStrokeClass(options.required("--class")), choice,
                                 realBrush(options));
}

int exportTrajectory(const std::vector<std::string>& arguments) {
    const std::optional<ParsedOptions> parsed = parseCommandLine(
        arguments, trajectorySpecs(),
        {"export trajectory",
         "--run RUN --class ID --out FILE.csv|FILE.json [--samples N [--seed S]] "
         "[--brush BRUSH.json]",
         "The learned trajectory (its mean, or N samples) in the stroke, board and robot "
         "frames with the joints reaching each point, in writing order, plus the planned "
         "motion per time step (tip in the board and robot frames, joint angles)."});
    if (!parsed) {
        return kExitSuccess;
    }
    const ParsedOptions& options = *parsed;
    const fs::path out = options.required("--out");
    const std::string ext = lowerExtension(out);
    if (ext != ".csv" && ext != ".json") {
        throw InputError("--out " + out.string() + ": the file name must end in .csv or .json");
    }
    checkWritableFile(out, "export trajectory --out");
    const TrajectoryExport exported = buildExport(options);
    writeFileAtomically(
        out, ext == ".csv" ? trajectoryExportCsv(exported) : trajectoryExportJson(exported));
    std::cout << "wrote " << out.string() << " (" << exported.points.size() << " points, "
              << exported.steps.size() << " time steps)\n";
    return kExitSuccess;
}

int exportJoints(const std::vector<std::string>& arguments) {
    const std::optional<ParsedOptions> parsed = parseCommandLine(
        arguments, trajectorySpecs(),
        {"export joints",
         "--run RUN --class ID --out FILE.csv [--samples N [--seed S]] [--brush BRUSH.json]",
         "The 4-axis arm's joint angles per time step while it writes the learned trajectory: "
         "sample,step,t_s,phase,theta1_deg..theta4_deg (degrees) and the tip in the robot "
         "frame (mm)."});
    if (!parsed) {
        return kExitSuccess;
    }
    const ParsedOptions& options = *parsed;
    const fs::path out = options.required("--out");
    checkWritableFile(out, "export joints --out");
    const TrajectoryExport exported = buildExport(options);
    writeFileAtomically(out, jointAnglesCsv(exported));
    std::cout << "wrote " << out.string() << " (" << exported.steps.size() << " time steps)\n";
    return kExitSuccess;
}

int exportProgram(const std::vector<std::string>& arguments) {
    std::vector<OptionSpec> specs{
        kRunOption,
        {"--class", "ID", "a class to write (repeatable: several strokes side by side)", true},
        {"--dialect", "D", "grbl, uarm or dobot"},
        {"--out", "FILE", "the program (G-code for grbl/uarm, a CSV point list for dobot)"},
        {"--gap", "MM", "space between side-by-side strokes' boxes (default 10)"},
        kBrushOption,
    };
    const std::vector<OptionSpec> shared = programChoiceSpecs();
    specs.insert(specs.end() - 1, shared.begin(), shared.end());
    const std::optional<ParsedOptions> parsed = parseCommandLine(
        arguments, specs,
        {"export program",
         "--run RUN --class ID... --dialect grbl|uarm|dobot --out FILE [--work-area "
         "X0,Y0,Z0,X1,Y1,Z1] [--dip-every N --dip-at X,Y,Z [--dip-wait S]] [--feed F] "
         "[--gap MM] [--offset X,Y,Z] [--brush BRUSH.json]",
         "A program for real hardware that writes each class's mean trajectory, with feeds "
         "from the simulated timing. Every point is checked against the work area (exit 2 "
         "naming the first one outside). Frames in docs/exports.md."});
    if (!parsed) {
        return kExitSuccess;
    }
    const ParsedOptions& options = *parsed;
    RunProgramOptions program;
    program.dialect = programDialectFromName(options.required("--dialect"));
    const fs::path run = options.required("--run");
    const fs::path out = options.required("--out");
    if (!options.has("--class")) {
        throw InputError("export program: give at least one --class");
    }
    checkWritableFile(out, "export program --out");
    const std::vector<StrokeClass> classes = chooseClasses(options);
    if (options.has("--gap")) {
        program.gapMm = parseNumberList(options.required("--gap"), "--gap", 1)[0];
        if (!(program.gapMm >= 0 && program.gapMm <= kMaxProgramCoordinateMm)) {
            throw InputError("--gap " + options.required("--gap") + ": the gap must be 0…" +
                             formatFixed(kMaxProgramCoordinateMm, 0) + " mm");
        }
    }
    const ProgramChoices choices = programChoices(options);
    program.offset = choices.offset;
    program.workArea = choices.workArea;
    program.dip = choices.dip;
    program.travelFeed = choices.travelFeed;
    program.brush = realBrush(options);
    writeFileAtomically(out, exportRunProgram(run, classes, program));
    const ProgramDialect dialect = program.dialect;
    const std::size_t strokes = classes.size();
    std::cout << "wrote " << out.string() << " (" << programDialectName(dialect) << ", " << strokes
              << " stroke" << (strokes == 1 ? "" : "s") << ")\n";
    return kExitSuccess;
}

}  // namespace

std::vector<BatchCommand> exportCommands() {
    return {
        {"export gallery", "contact sheet of a run's galleries (PNG, SVG or PDF)", exportGallery},
        {"export trajectory",
         "a learned trajectory in every frame, with its timed motion (CSV/JSON)", exportTrajectory},
        {"export joints", "the arm's joint angles per time step (CSV)", exportJoints},
        {"export program", "a machine program: GRBL or uArm G-code, Dobot point list",
         exportProgram},
    };
}

}  // namespace calligraphy::batch
