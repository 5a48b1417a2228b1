// SPDX-License-Identifier: Apache-2.0
// `--batch render` (one moment of the arm writing a run's learned stroke, as a PNG) and
// `--batch export video` (the whole movement as MP4 or AVI): the 3D scene through OSMesa.

#include <cmath>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>

#include "batch/batch_command.h"
#include "batch/batch_main.h"
#include "batch/command_line.h"
#include "batch/common_options.h"
#include "batch/stop_on_signals.h"
#include "core/atomic_file.h"
#include "core/errors.h"
#include "io/color_image_file.h"
#include "learning/learned_model.h"
#include "render/offscreen_renderer.h"
#include "render/writing_render.h"
#include "render/writing_video.h"

namespace calligraphy::batch {

namespace {

const std::vector<OptionSpec>& cameraSpecs() {
    static const std::vector<OptionSpec> specs{
        {"--azimuth", "DEG",
         "camera azimuth about the vertical, 0 = from in front of the robot, 90 = from its "
         "left (default 118)"},
        {"--elevation", "DEG", "camera elevation above the table, −89…89 (default 26)"},
        {"--distance", "MM", "camera distance from its target (default 560)"},
        {"--target", "X,Y,Z", "the point the camera orbits, robot frame mm (default 135,5,85)"},
        {"--no-grid", "", "leave out the red 米字格 practice grid round the stroke box"},
    };
    return specs;
}

render::OrbitView parseCamera(const ParsedOptions& options) {
    render::OrbitView view = render::defaultOrbitView();
    view.azimuth = parseNumber(options, "--azimuth", view.azimuth, -360, 360);
    view.elevation = parseNumber(options, "--elevation", view.elevation, -89, 89);
    view.distance = parseNumber(options, "--distance", view.distance, 50, 10000);
    if (options.has("--target")) {
        const std::string& text = options.required("--target");
        std::istringstream stream(text);
        char c1 = 0, c2 = 0;
        double x = 0, y = 0, z = 0;
        if (!(stream >> x >> c1 >> y >> c2 >> z) || c1 != ',' || c2 != ',' || !stream.eof() ||
            !std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) {
            throw InputError("--target: '" + text + "' is not X,Y,Z in mm (e.g. 170,0,70)");
        }
        view.target = {x, y, z};
    }
    render::checkOrbitView(view);
    return view;
}

std::vector<OptionSpec> withCamera(std::vector<OptionSpec> specs) {
    for (const OptionSpec& spec : cameraSpecs()) {
        specs.push_back(spec);
    }
    return specs;
}

int renderStroke(const std::vector<std::string>& arguments) {
    const std::vector<OptionSpec> specs = withCamera({
        {"--run", "RUN", "run folder written by learn or run (RUN/<class>/model.json)"},
        {"--class", "ID", "the stroke class whose learned stroke is drawn"},
        {"--out", "FILE.png", "the picture (RGB PNG)"},
        {"--size", "WxH", "picture size in px (default 1280x720)"},
        {"--frame", "K", "time step K of the motion (0 = first; 1 ms each)"},
        {"--t", "T",
         "moment as a fraction of the motion, 0…1 (default 1: the stroke finished, the brush "
         "lifted above its end)"},
    });
    const std::optional<ParsedOptions> parsed = parseCommandLine(
        arguments, specs,
        {"render",
         "--run RUN --class ID --out FILE.png [--size WxH] [--frame K | --t 0..1] "
         "[--azimuth DEG] [--elevation DEG] [--distance MM] [--target X,Y,Z] [--no-grid]",
         "Draws the 3D scene of the paper's Fig. 9 — the 4-axis arm, the board with the ink "
         "written so far, the table — at one moment of writing the class's learned stroke "
         "(the mean trajectory of RUN/<class>/model.json, default writing set-up), headless "
         "through OSMesa. Prints the moment shown and the brush tip's position."});
    if (!parsed) {
        return kExitSuccess;
    }
    const ParsedOptions& options = *parsed;
    const std::filesystem::path run = options.required("--run");
    const StrokeClass stroke = parseStrokeClass(options.required("--class"));
    const std::string out = options.required("--out");
    checkWritableFile(out, "render --out");
    if (options.has("--frame") && options.has("--t")) {
        throw InputError("render: give --frame or --t, not both");
    }
    render::WritingRenderOptions view;
    if (options.has("--size")) {
        parseSize(options.required("--size"), view.width, view.height);
    }
    view.view = parseCamera(options);
    view.showGrid = !options.has("--no-grid");

    const LearnedModel learned = readLearnedModel(run, stroke);
    const WritingSetup setup = defaultWritingSetup();
    const WritingMotion motion = planWritingMotion(setup, meanTrajectory(learned));
    std::size_t step = motion.stepAt(render::kDefaultRenderMoment);
    if (options.has("--frame")) {
        step = static_cast<std::size_t>(
            options.integer("--frame", 0, 0, static_cast<long>(motion.steps()) - 1));
    } else if (options.has("--t")) {
        step = motion.stepAt(parseNumber(options, "--t", 1, 0, 1));
    }
    render::OffscreenRenderer renderer;
    const ColorImage image = render::renderWritingStep(renderer, setup, motion, step, view);
    writeColorPngFile(image, out);
    const Eigen::Vector3d tip = motion.boardTip[step];
    std::ostringstream report;
    report.precision(4);
    report << "wrote " << out << " (" << image.width << "×" << image.height << ", "
           << strokeClassInfo(stroke).id << ", step " << step << " of " << motion.steps()
           << ", t = " << motion.timeStep * static_cast<double>(step) << " s; brush tip at board ("
           << tip.x() << ", " << tip.y() << ") mm, ";
    if (tip.z() < 0) {
        report << -tip.z() << " mm deep)\n";
    } else {
        report << "above the paper)\n";
    }
    std::cout << report.str();
    return kExitSuccess;
}

int exportVideo(const std::vector<std::string>& arguments) {
    const std::vector<OptionSpec> specs = withCamera({
        {"--run", "RUN", "run folder written by learn or run (RUN/<class>/model.json)"},
        {"--class", "ID", "the stroke class whose learned stroke is written"},
        {"--out", "FILE.mp4|FILE.avi",
         "the video: .mp4 (MP4, H.264 or else mp4v; AVI/MJPG beside it where this OpenCV has no "
         "MP4 "
         "encoder) or .avi (MJPG)"},
        {"--size", "WxH", "frame size in px, even numbers (default 960x540)"},
        {"--fps", "N", "frames per second, 1…120 (default 30)"},
        {"--speed", "X", "playback speed, 1 = real time (default 0.5: half speed)"},
        {"--hold", "S", "seconds the finished stroke stays on screen at the end (default 1)"},
        {"--orbit", "DEG", "the camera turns this many degrees round the scene (default 0)"},
    });
    const std::optional<ParsedOptions> parsed = parseCommandLine(
        arguments, specs,
        {"export video",
         "--run RUN --class ID --out FILE.mp4|FILE.avi [--size WxH] [--fps N] [--speed X] "
         "[--hold S] [--orbit DEG] [camera options as for render]",
         "Renders the arm writing the class's learned stroke (the mean trajectory of "
         "RUN/<class>/model.json), the ink appearing as the brush moves, through OSMesa, and "
         "encodes it with OpenCV's VideoWriter, for teaching. Prints the file, container, "
         "codec and frame count actually written."});
    if (!parsed) {
        return kExitSuccess;
    }
    const ParsedOptions& options = *parsed;
    const std::filesystem::path run = options.required("--run");
    const StrokeClass stroke = parseStrokeClass(options.required("--class"));
    const std::filesystem::path out = options.required("--out");
    render::VideoOptions video;
    if (options.has("--size")) {
        parseSize(options.required("--size"), video.frame.width, video.frame.height);
    }
    video.frame.view = parseCamera(options);
    video.frame.showGrid = !options.has("--no-grid");
    video.fps = parseNumber(options, "--fps", video.fps, 1, 120);
    video.speed = parseNumber(options, "--speed", video.speed, 0.05, 20);
    video.holdSeconds = parseNumber(options, "--hold", video.holdSeconds, 0, 60);
    video.orbitDegrees = parseNumber(options, "--orbit", video.orbitDegrees, -720, 720);

    const LearnedModel learned = readLearnedModel(run, stroke);
    int lastDecile = -1;
    // Ctrl-C or SIGTERM stops between two frames, and the half-written video goes.
    const StopOnSignals handlers;
    const render::VideoResult result = render::writeWritingVideo(
        defaultWritingSetup(), meanTrajectory(learned), out, video, [&](int done, int total) {
            throwIfStopRequested();
            const int decile = 10 * done / total;
            if (decile != lastDecile) {
                std::cerr << "export video: frame " << done << "/" << total << "\n";
                lastDecile = decile;
            }
        });
    std::ostringstream report;
    report << "wrote " << result.file.string() << " (" << result.container << "/" << result.codec
           << ", " << result.frames << " frames, " << result.width << "×" << result.height << " at "
           << result.fps << " fps, " << strokeClassInfo(stroke).id << ")";
    if (result.file != out) {
        report << "; no MP4 encoder of this OpenCV opened (the folder takes files), so AVI/MJPG "
                  "instead of "
               << out.string();
    }
    std::cout << report.str() << "\n";
    return kExitSuccess;
}

}  // namespace

std::vector<BatchCommand> renderCommands() {
    return {
        {"render", "draws the arm writing a learned stroke (3D, OSMesa) to a PNG", renderStroke},
        {"export video", "a video of the arm writing a learned stroke (MP4, else AVI/MJPG)",
         exportVideo}};
}

}  // namespace calligraphy::batch
