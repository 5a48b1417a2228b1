// SPDX-License-Identifier: Apache-2.0
// `--batch calibrate sheet|measure`: brush calibration (docs/calibration.md). The
// sheet of test lines at known depths goes out as a simulated image or as a machine program;
// a photo of it comes back, its line widths are measured and the depth→width law is fitted
// and saved as a brush profile that `write --brush` and the exports use.

#include <filesystem>
#include <iomanip>
#include <iostream>
#include <optional>

#include "batch/batch_command.h"
#include "batch/batch_main.h"
#include "batch/command_line.h"
#include "batch/common_options.h"
#include "calibration/brush_profile_file.h"
#include "calibration/calibration_sheet.h"
#include "calibration/line_width_measurement.h"
#include "core/atomic_file.h"
#include "core/csv_number.h"
#include "core/errors.h"
#include "export/program_layout.h"
#include "io/image_file.h"
#include "robot/camera.h"

namespace calligraphy::batch {

namespace {

namespace fs = std::filesystem;

// The sheet image's resolution (and the ink canvas the simulated photo is taken of).
constexpr double kSheetPixelsPerMm = 10;

const OptionSpec kDepthsOption{
    "--depths", "D1,D2,...",
    "the test lines' depths in mm, top to bottom (default 0.5,1,2,3,4,5; measure needs the same)"};

std::vector<double> chosenDepths(const ParsedOptions& options) {
    if (!options.has("--depths")) {
        return defaultCalibrationDepths();
    }
    return parseNumberList(options.required("--depths"), "--depths");
}

std::string lowerExtension(const fs::path& path) {
    std::string ext = path.extension().string();
    for (char& c : ext) {
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }
    return ext;
}

int calibrationSheetCommand(const std::vector<std::string>& arguments) {
    const std::vector<OptionSpec> specs{
        {"--out", "FILE",
         "SHEET.png (the sheet as the simulated brush writes it, 10 px/mm) or SHEET.gcode / "
         "SHEET.csv (the program a real robot runs to write it)"},
        kDepthsOption,
        {"--dialect", "D", "for a program: grbl (default), uarm or dobot"},
        {"--offset", "X,Y,Z", "uarm/dobot: the robot frame's origin in the arm's base frame, mm"},
        {"--brush", "BRUSH.json", "simulate this brush profile instead of the default brush"},
        {"--photo-out", "PHOTO.png",
         "also the studio camera's photo of the simulated sheet (perspective, blur, noise): a "
         "photo `calibrate measure` can read"},
        {"--seed", "N", "seed of the photo's sensor noise (default 1)"},
    };
    const std::optional<ParsedOptions> parsed = parseCommandLine(
        arguments, specs,
        {"calibrate sheet",
         "--out SHEET.png|SHEET.gcode|SHEET.csv [--depths D1,D2,...] [--dialect "
         "grbl|uarm|dobot] [--offset X,Y,Z] [--brush BRUSH.json] [--photo-out PHOTO.png] "
         "[--seed N]",
         "Writes the brush calibration sheet: one straight line per depth across the board. "
         "Have the robot write it (the program), photograph it with the board camera, then "
         "run `calibrate measure`."});
    if (!parsed) {
        return kExitSuccess;
    }
    const ParsedOptions& options = *parsed;
    WritingSetup setup = defaultWritingSetup();
    if (options.has("--brush")) {
        setup.brush = readBrushProfileFile(options.required("--brush"));
    }
    const CalibrationSheet sheet =
        calibrationSheet(setup.board, chosenDepths(options), setup.brush.hairLength);
    const fs::path out = options.required("--out");
    const std::string ext = lowerExtension(out);
    if (ext == ".png") {
        const GrayImage ink = calibrationSheetInk(setup, sheet, kSheetPixelsPerMm);
        GrayImage paper = ink;
        for (float& v : paper.pixels) {
            v = 1.0f - v;  // dark ink on white paper, as printed
        }
        writePngFile(paper, out);
    } else if (ext == ".gcode" || ext == ".nc" || ext == ".csv") {
        ProgramOptions program;
        program.dialect = programDialectFromName(options.value("--dialect", "grbl"));
        Eigen::Vector3d offset = Eigen::Vector3d::Zero();
        if (options.has("--offset")) {
            const std::vector<double> v =
                parseNumberList(options.required("--offset"), "--offset", 3);
            offset = {v[0], v[1], v[2]};
        }
        program.programFromBoard = programFrame(program.dialect, setup, offset);
        program.workArea = defaultWorkArea(setup, program.programFromBoard);
        program.headerLines = {"brush calibration sheet: " + std::to_string(sheet.depths.size()) +
                               " test lines, left to right, top to bottom, at the depths given "
                               "(then photograph the board and run `calibrate measure`)"};
        writeFileAtomically(out, machineProgram(calibrationToolPaths(setup, sheet), program));
    } else {
        throw InputError("--out " + out.string() +
                         ": the file name must end in .png (image) or .gcode/.nc/.csv (program)");
    }
    if (options.has("--photo-out")) {
        const GrayImage ink = calibrationSheetInk(setup, sheet, kSheetPixelsPerMm);
        const auto seed = static_cast<std::uint64_t>(options.integer("--seed", 1, 0, 1L << 62));
        writePngFile(
            capturePhoto(defaultCamera(setup.board), setup.board, ink, kSheetPixelsPerMm, seed),
            options.required("--photo-out"));
    }
    std::cout << "wrote " << out.string() << " (" << sheet.depths.size() << " test lines)\n";
    return kExitSuccess;
}

int calibrationMeasureCommand(const std::vector<std::string>& arguments) {
    const std::vector<OptionSpec> specs{
        {"--photo", "PHOTO", "the board camera's photo of the written sheet (PNG, JPEG, ...)"},
        {"--out", "BRUSH.json", "the brush profile (format in docs/calibration.md)"},
        kDepthsOption,
    };
    const std::optional<ParsedOptions> parsed = parseCommandLine(
        arguments, specs,
        {"calibrate measure", "--photo PHOTO --out BRUSH.json [--depths D1,D2,...]",
         "Reads a photo of the calibration sheet through the camera pipeline (rectified by the "
         "board's known corners), measures each test line's width, fits width = 2*k*depth^e "
         "and saves the brush profile."});
    if (!parsed) {
        return kExitSuccess;
    }
    const ParsedOptions& options = *parsed;
    const fs::path photoPath = options.required("--photo");
    const fs::path out = options.required("--out");
    const WritingSetup setup = defaultWritingSetup();
    const CalibrationSheet sheet = calibrationSheet(setup.board, chosenDepths(options));
    const Camera camera = defaultCamera(setup.board);
    const GrayImage photo = readGrayImageFile(photoPath);
    if (photo.width != camera.width || photo.height != camera.height) {
        throw InputError("calibration photo " + photoPath.string() + " is " +
                         std::to_string(photo.width) + "x" + std::to_string(photo.height) +
                         ", the board camera's are " + std::to_string(camera.width) + "x" +
                         std::to_string(camera.height) +
                         (photo.width == camera.height && photo.height == camera.width
                              ? " (it looks turned by 90°: turn it back)"
                              : ""));
    }
    BrushProfileRecord record;
    record.measurements = measureLineWidths(camera, setup.board, photo, sheet);
    record.profile = fitBrushProfile(record.measurements);
    brushFromProfile(record.profile);  // refuses a fit no brush has
    record.rmsError = profileRmsError(record.profile, record.measurements);
    record.source = photoPath.string();
    writeFileAtomically(out, brushProfileJson(record));
    std::cout << std::fixed << std::setprecision(3);
    for (const LineWidth& w : record.measurements) {
        std::cout << "depth " << w.depth << " mm: width " << w.width << " mm\n";
    }
    std::cout << "fit: width = 2 * " << record.profile.radiusGain << " * depth^"
              << record.profile.radiusExponent << " (rms error " << record.rmsError
              << " mm); wrote " << out.string() << "\n";
    return kExitSuccess;
}

}  // namespace

std::vector<BatchCommand> calibrationCommands() {
    return {
        {"calibrate sheet", "brush calibration: the test-line sheet (image or machine program)",
         calibrationSheetCommand},
        {"calibrate measure", "brush calibration: measures a photo of the sheet, saves the profile",
         calibrationMeasureCommand},
    };
}

}  // namespace calligraphy::batch
