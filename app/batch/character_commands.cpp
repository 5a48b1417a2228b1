// SPDX-License-Identifier: Apache-2.0
// `--batch write-text` and `--batch character-benchmark` (docs/characters.md): whole characters
// composed from a run's learned models, written by the arm in a character box and measured against
// the font's glyphs.

#include <iostream>
#include <optional>
#include <sstream>

#include "batch/batch_command.h"
#include "batch/batch_main.h"
#include "batch/command_line.h"
#include "batch/common_options.h"
#include "batch/program_options.h"
#include "batch/stop_on_signals.h"
#include "characters/benchmark_set.h"
#include "characters/character_text.h"
#include "characters/text_sheet.h"
#include "characters/text_writing.h"
#include "core/atomic_file.h"
#include "core/csv_number.h"
#include "core/errors.h"
#include "export/program_layout.h"
#include "render/writing_video.h"

namespace calligraphy::batch {

namespace {

namespace fs = std::filesystem;

constexpr double kMinCharacterBoxMm = 5;

// The options both commands share: the models, where to write, and how.
std::vector<OptionSpec> sharedSpecs() {
    return {
        {"--models", "RUN",
         "a run folder with <class>/model.json (`learn --out`, or DIR/run of "
         "`run --out DIR`)"},
        {"--out", "DIR", "where the images and figures go (created if missing)"},
        {"--style", "STYLE", "neat (each model's mean; default) or varied (a seeded sample)"},
        {"--seed", "N", "seed of the varied style's samples (default 1)"},
        {"--size", "MM", "the character box's side on the board (default 60, the stroke box)"},
        {"--pixels", "N", "em-square images and figures at N×N pixels (default 256)"},
        {"--columns", "N", "characters per row of sheet.png (default 10)"},
        {"--refine", "",
         "refine each placed stroke against the glyph's own stroke (differential evolution over "
         "its points and pressures, IoU at 128 px; off by default)"},
        {"--refine-generations", "N", "DE generations per stroke when refining (default 80)"},
        {"--writer", "KIND",
         "kinematic (the tip follows the plan; default) or simulated (the arm in Bullet)"},
        {"--refine-points", "N", "resample each placed stroke to N points before refining"},
        {"--follow-median", "F",
         "how far each placed model point moves onto the glyph's median, 0 (the rigid fit "
         "alone) to 1 (default: the placement's, see the manual)"},
        {"--model-pressure", "W",
         "how much of the model's own pressure profile survives placement, 0 (the outline's "
         "width) to 1 (default: the placement's)"},
        kDatasetOption,
    };
}

TextJob sharedJob(const ParsedOptions& options) {
    TextJob job;
    job.models = options.required("--models");
    job.out = options.required("--out");
    job.composition.style = compositionStyleFromName(options.value("--style", "neat"));
    job.composition.seed = static_cast<std::uint64_t>(options.integer("--seed", 1, 0, 1L << 62));
    if (options.has("--size")) {
        job.boxMm = parseNumberList(options.required("--size"), "--size", 1)[0];
        // Below a few millimetres the brush's own footprint is bigger than the character: a
        // "character" of 1 nm is no size to send a machine.
        if (!(job.boxMm >= kMinCharacterBoxMm)) {
            throw InputError("--size " + options.required("--size") +
                             ": the character box must be at least " +
                             formatFixed(kMinCharacterBoxMm, 0) + " mm");
        }
    }
    job.pixels = static_cast<int>(options.integer("--pixels", 256, 32, 2048));
    job.columns = static_cast<int>(options.integer("--columns", 10, 1, 100));
    job.writer = writerKindFromName(options.value("--writer", "kinematic"));
    job.refinement.enabled = options.has("--refine");
    job.refinement.generations = static_cast<int>(
        options.integer("--refine-generations", RefinementSettings{}.generations, 0, 10000));
    job.refinement.seed = job.composition.seed;
    job.refinement.points = static_cast<int>(options.integer("--refine-points", 0, 0, 64));
    const auto fraction = [&](const char* name, double fallback) {
        if (!options.has(name)) {
            return fallback;
        }
        const double value = parseNumberList(options.required(name), name, 1)[0];
        if (!(value >= 0 && value <= 1)) {
            throw InputError(std::string(name) + " " + options.required(name) +
                             ": must be between 0 and 1");
        }
        return value;
    };
    PlacementSettings& placement = job.composition.placement;
    placement.followMedian = fraction("--follow-median", placement.followMedian);
    placement.modelPressureWeight = fraction("--model-pressure", placement.modelPressureWeight);
    return job;
}

void printSummary(const std::string& command, const TextJob& job, const TextJobResult& result) {
    std::ostringstream out;
    const auto line = [&](const char* what, const InkSummary& ink) {
        out << "  " << what << ": IoU " << formatFixed(ink.iou, 3) << ", Chamfer "
            << formatFixed(ink.chamferUnits, 1) << " font units, XOR "
            << formatFixed(ink.xorPixels, 0) << " px\n";
    };
    out << command << ": " << result.measures.size() << " characters ("
        << compositionStyleName(job.composition.style)
        << (job.refinement.enabled ? ", refined" : "") << ", " << writerKindName(job.writer)
        << " writer, " << job.boxMm << " mm box, " << job.pixels << " px em square) into "
        << job.out.string() << "\n";
    std::size_t strokes = 0;
    for (const CharacterMeasure& m : result.measures) {
        strokes += m.strokes.size();
    }
    line("written (mean)   ", result.written);
    line("round pen (mean) ", result.roundPen);
    out << "  quiz check       : " << formatFixed(result.quizStrokesAccepted * 100, 1)
        << " % of strokes, " << formatFixed(result.quizCharactersAccepted * 100, 1)
        << " % of characters accepted\n"
        << "  blobs            : " << result.blobStrokes << " of " << strokes << " strokes\n";
    std::cout << out.str();
}

TextJobResult runWithProgress(const StrokeDataset& dataset, const TextJob& job,
                              const std::string& command) {
    return runTextJob(dataset, job, [&](std::size_t done, std::size_t count) {
        if (done == count || done % 20 == 0) {
            std::cerr << command << ": " << done << "/" << count << " characters\n";
        }
    });
}

// The whole text on one board, settled before any character is composed: its layout (which
// refuses a box the arm cannot reach), the program's options and the places both go, so that a
// refusal comes at once, not after the composing.
struct BoardPlan {
    std::optional<TextSheet> sheet;
    std::optional<ProgramOptions> program;
    fs::path programFile;
    std::optional<render::VideoOptions> video;
    fs::path videoFile;
};

BoardPlan planBoard(const ParsedOptions& options, const TextJob& job) {
    BoardPlan plan;
    const bool program = options.has("--program"), video = options.has("--video");
    if (!program && !video) {
        for (const char* name : {"--layout", "--per-line"}) {
            if (options.has(name)) {
                throw InputError(std::string("write-text: ") + name +
                                 " lays out the board of --program or --video; give one of them");
            }
        }
    }
    if (!program) {
        for (const OptionSpec& spec : programChoiceSpecs()) {
            if (options.has(spec.name)) {
                throw InputError("write-text: " + spec.name +
                                 " is an option of the machine program; give --program too");
            }
        }
    }
    if (!video) {
        for (const char* name : {"--video-size", "--video-fps", "--video-speed"}) {
            if (options.has(name)) {
                throw InputError(std::string("write-text: ") + name + " goes with --video FILE");
            }
        }
    }
    if (!program && !video) {
        return plan;
    }
    TextSheetLayout layout;
    layout.direction = textDirectionFromName(options.value("--layout", "rows"));
    layout.perLine = static_cast<int>(options.integer("--per-line", 0, 0, 1000));
    layout.boxMm = job.boxMm;
    plan.sheet = layTextSheet(job.characters.size(), layout);
    if (program) {
        ProgramOptions settings;
        settings.dialect = programDialectFromName(options.required("--program"));
        const ProgramChoices choices = programChoices(options);
        settings.programFromBoard =
            programFrame(settings.dialect, plan.sheet->board, choices.offset);
        settings.workArea = choices.workArea.value_or(
            defaultWorkArea(plan.sheet->board, settings.programFromBoard));
        checkWorkArea(settings.workArea, "write-text: the work area");
        settings.dip = choices.dip;
        settings.travelFeed = choices.travelFeed;
        settings.headerLines.push_back("text written from the models of " + job.models.string() +
                                       ", " + textDirectionName(layout.direction) + ", " +
                                       formatFixed(job.boxMm, 0) + " mm boxes");
        plan.programFile =
            job.out / (settings.dialect == ProgramDialect::Dobot ? "program.csv" : "program.gcode");
        checkWritableFile(plan.programFile, "write-text --program");
        plan.program = settings;
    }
    if (video) {
        render::VideoOptions settings;
        settings.frame.width = 640;
        settings.frame.height = 360;
        if (options.has("--video-size")) {
            parseSize(options.required("--video-size"), settings.frame.width, settings.frame.height,
                      "--video-size");
        }
        settings.fps = parseNumber(options, "--video-fps", 15, 1, 120);
        settings.speed = parseNumber(options, "--video-speed", 1, 0.05, 20);
        plan.videoFile = options.required("--video");
        render::checkVideoOutput(plan.videoFile, "write-text --video");
        plan.video = settings;
    }
    return plan;
}

// The whole text on one board: its machine program and the video of the arm writing it.
void writeBoardOutputs(const BoardPlan& plan, const TextJobResult& result) {
    if (plan.program) {
        const std::vector<ToolPath> paths = textToolPaths(*plan.sheet, result.composed);
        writeFileAtomically(plan.programFile, machineProgram(paths, *plan.program));
        std::cout << "wrote " << plan.programFile.string() << " ("
                  << programDialectName(plan.program->dialect) << ", " << paths.size()
                  << " strokes, " << plan.sheet->board.board.width << " × "
                  << plan.sheet->board.board.height << " mm board)\n";
    }
    if (plan.video) {
        const CharacterMotion motion = planTextMotion(*plan.sheet, result.composed);
        int lastDecile = -1;
        // Ctrl-C or SIGTERM stops between two frames, and the half-written video goes.
        const StopOnSignals handlers;
        const render::VideoResult written = render::writeWritingVideo(
            plan.sheet->board, motion.motion, plan.videoFile, *plan.video,
            [&](int done, int total) {
                throwIfStopRequested();
                const int decile = 10 * done / total;
                if (decile != lastDecile) {
                    std::cerr << "video: frame " << done << "/" << total << "\n";
                    lastDecile = decile;
                }
            });
        std::cout << "wrote " << written.file.string() << " (" << written.container << "/"
                  << written.codec << ", " << written.frames << " frames, "
                  << formatFixed(motion.motion.duration(), 1) << " s of writing)\n";
    }
}

int writeText(const std::vector<std::string>& arguments) {
    std::vector<OptionSpec> specs = sharedSpecs();
    specs.push_back({"--text", "TEXT", "the characters to write (UTF-8; spaces are skipped)"});
    specs.push_back({"--program", "DIALECT",
                     "also DIR/program.gcode (grbl, uarm) or DIR/program.csv (dobot): the whole "
                     "text on one board, stroke order kept, every point checked against the "
                     "work area"});
    specs.push_back(
        {"--video", "FILE.mp4", "also a video of the arm writing the whole text on one board"});
    specs.push_back({"--layout", "rows|columns",
                     "the board: rows left to right (default) or columns top to bottom, the "
                     "first at the right (traditional)"});
    specs.push_back({"--per-line", "N",
                     "characters per row or column on the board (default: "
                     "a square-ish block)"});
    specs.push_back({"--video-size", "WxH", "video frame size (default 640x360)"});
    specs.push_back({"--video-fps", "N", "video frames per second (default 15)"});
    specs.push_back({"--video-speed", "X", "video playback speed, 1 = real time (default 1)"});
    const std::vector<OptionSpec> program = programChoiceSpecs();
    specs.insert(specs.end(), program.begin(), program.end());
    const std::optional<ParsedOptions> parsed = parseCommandLine(
        arguments, specs,
        {"write-text",
         "--models RUN --text TEXT --out DIR [--style neat|varied] [--seed N] [--size MM] "
         "[--pixels N] [--columns N] [--refine [--refine-generations N]] [--program DIALECT "
         "[program options as for export program]] [--video FILE.mp4 [--video-size WxH] "
         "[--video-fps N] [--video-speed X]] [--layout rows|columns] [--per-line N]",
         "Composes each character of TEXT from the run's learned stroke models (each stroke's "
         "type's model placed on the character's stroke), writes it with the arm in the "
         "character box and compares its ink with the font's glyph. Writes DIR/<U+XXXX>.png "
         "(written beside the glyph), sheet.png, metrics.csv, strokes.csv, types.csv and "
         "summary.csv; with --program and --video, the whole text on one board as a machine "
         "program and a video of the arm writing it."});
    if (!parsed) {
        return kExitSuccess;
    }
    StrokeDataset storage;
    const StrokeDataset& dataset = chooseDataset(*parsed, storage);
    TextJob job = sharedJob(*parsed);
    job.characters = parseCharacterText(dataset, parsed->required("--text"));
    // Every place written and every number of the board checked before the composing.
    checkWritableFolder(job.out, "write-text --out");
    const BoardPlan board = planBoard(*parsed, job);
    const TextJobResult result = runWithProgress(dataset, job, "write-text");
    printSummary("write-text", job, result);
    writeBoardOutputs(board, result);
    return kExitSuccess;
}

int characterBenchmark(const std::vector<std::string>& arguments) {
    std::vector<OptionSpec> specs = sharedSpecs();
    specs.push_back({"--no-images", "", "leave out the per-character DIR/<U+XXXX>.png"});
    const std::optional<ParsedOptions> parsed = parseCommandLine(
        arguments, specs,
        {"character-benchmark",
         "--models RUN --out DIR [--style neat|varied] [--seed N] [--size MM] [--pixels N] "
         "[--no-images] [--refine [--refine-generations N]]",
         "write-text on the fixed benchmark set: 永, the 100 test-split characters with the "
         "most strokes and 100 other test-split characters (seed 20190610). Prints the mean "
         "IoU, Chamfer distance and XOR of the written characters and of the round-pen "
         "yardstick; the files are write-text's."});
    if (!parsed) {
        return kExitSuccess;
    }
    StrokeDataset storage;
    const StrokeDataset& dataset = chooseDataset(*parsed, storage);
    TextJob job = sharedJob(*parsed);
    checkWritableFolder(job.out, "character-benchmark --out");
    job.characters = characterBenchmarkSet(dataset);
    job.characterImages = !parsed->has("--no-images");
    if (job.characters.empty()) {
        throw InputError("character-benchmark: the dataset has no test-split characters");
    }
    const TextJobResult result = runWithProgress(dataset, job, "character-benchmark");
    printSummary("character-benchmark", job, result);
    return kExitSuccess;
}

}  // namespace

std::vector<BatchCommand> characterCommands() {
    return {{"write-text",
             "writes whole characters from the learned strokes, measured against "
             "the glyphs",
             writeText},
            {"character-benchmark",
             "write-text on the fixed benchmark set (永 + 200 test characters), mean figures",
             characterBenchmark}};
}

}  // namespace calligraphy::batch
