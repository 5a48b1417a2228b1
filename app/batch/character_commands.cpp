// `--batch write-text` and `--batch character-benchmark` (issue 15): whole characters composed
// from a run's learned models, written by the arm in a character box and measured against the
// font's glyphs.

#include <iostream>
#include <optional>
#include <sstream>

#include "batch/batch_command.h"
#include "batch/batch_main.h"
#include "batch/command_line.h"
#include "batch/common_options.h"
#include "characters/benchmark_set.h"
#include "characters/character_text.h"
#include "characters/text_writing.h"
#include "core/csv_number.h"
#include "core/errors.h"

namespace calligraphy::batch {

namespace {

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
        {"--refine-points", "N", "resample each placed stroke to N points before refining"},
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
    }
    job.pixels = static_cast<int>(options.integer("--pixels", 256, 32, 2048));
    job.columns = static_cast<int>(options.integer("--columns", 10, 1, 100));
    job.refinement.enabled = options.has("--refine");
    job.refinement.generations = static_cast<int>(
        options.integer("--refine-generations", RefinementSettings{}.generations, 0, 10000));
    job.refinement.seed = job.composition.seed;
    job.refinement.points = static_cast<int>(options.integer("--refine-points", 0, 0, 64));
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
        << (job.refinement.enabled ? ", refined" : "") << ", " << job.boxMm << " mm box, "
        << job.pixels << " px em square) into " << job.out.string() << "\n";
    line("written (mean)   ", result.written);
    line("round pen (mean) ", result.roundPen);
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

int writeText(const std::vector<std::string>& arguments) {
    std::vector<OptionSpec> specs = sharedSpecs();
    specs.push_back({"--text", "TEXT", "the characters to write (UTF-8; spaces are skipped)"});
    const std::optional<ParsedOptions> parsed = parseCommandLine(
        arguments, specs,
        {"write-text",
         "--models RUN --text TEXT --out DIR [--style neat|varied] [--seed N] [--size MM] "
         "[--pixels N] [--columns N] [--refine [--refine-generations N]]",
         "Composes each character of TEXT from the run's learned stroke models (each stroke's "
         "type's model placed on the character's stroke), writes it with the arm in the "
         "character box and compares its ink with the font's glyph. Writes DIR/<U+XXXX>.png "
         "(written beside the glyph), sheet.png, metrics.csv, strokes.csv, types.csv and "
         "summary.csv."});
    if (!parsed) {
        return kExitSuccess;
    }
    StrokeDataset storage;
    const StrokeDataset& dataset = chooseDataset(*parsed, storage);
    TextJob job = sharedJob(*parsed);
    job.characters = parseCharacterText(dataset, parsed->required("--text"));
    const TextJobResult result = runWithProgress(dataset, job, "write-text");
    printSummary("write-text", job, result);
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
