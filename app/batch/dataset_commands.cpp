// SPDX-License-Identifier: Apache-2.0
// `--batch dataset info | export | build`: the shipped stroke dataset, headless.

#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <optional>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "batch/batch_command.h"
#include "batch/batch_main.h"
#include "batch/command_line.h"
#include "batch/common_options.h"
#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/image_grid.h"
#include "io/image_file.h"
#include "strokes/dataset_builder.h"
#include "strokes/dataset_checks.h"
#include "strokes/dataset_file.h"
#include "strokes/training_sets.h"

namespace calligraphy::batch {

namespace {

std::size_t distinctCharacters(const std::vector<SampleSpec>& samples) {
    std::set<std::uint32_t> characters;
    for (const SampleSpec& sample : samples) {
        characters.insert(sample.source.character);
    }
    return characters.size();
}

int datasetInfo(const std::vector<std::string>& arguments) {
    const std::vector<OptionSpec> specs{kDatasetOption,
                                        {"--json", "", "print JSON instead of a table"}};
    const std::optional<ParsedOptions> parsed =
        parseCommandLine(arguments, specs,
                         {"dataset info", "[--dataset FILE] [--json]",
                          "Per stroke class: the real strokes available on each side of the "
                          "by-character split, how many the 500-image training set and the "
                          "test set use, how many training images are augmented, and from "
                          "how many source characters."});
    if (!parsed) {
        return kExitSuccess;
    }
    const ParsedOptions& options = *parsed;
    StrokeDataset storage;
    const StrokeDataset& dataset = chooseDataset(options, storage);

    nlohmann::ordered_json report;
    report["format_version"] = kDatasetFormatVersion;
    report["source"] = options.value("--dataset", "embedded");
    report["characters"] = dataset.characters().size();
    report["strokes"] = dataset.strokeCount();
    report["provenance"] = dataset.provenance();
    const SelectionOptions selectionOptions;
    report["train_size"] = selectionOptions.trainSize;
    report["test_size"] = selectionOptions.testSize;
    report["selection_seed"] = selectionOptions.seed;
    // The nine classes, then the other stroke types: each learnable one has its sets
    // as a class has; a rarer one only its counts and the class that writes it.
    const auto entryFor = [&](const StrokeClassInfo& info) {
        nlohmann::ordered_json entry;
        entry["id"] = info.id;
        entry["hanzi"] = info.hanzi;
        entry["pinyin"] = info.pinyin;
        entry["english"] = info.english;
        const bool learnable = isLearnable(dataset, info.stroke);
        if (!isPaperClass(info.stroke)) {
            entry["learnable"] = learnable;
            entry["stand_in"] = strokeClassInfo(info.writtenBy).id;
        }
        if (!learnable) {
            entry["train"] = {{"available", dataset.strokesOf(info.stroke, Split::Train).size()}};
            entry["test"] = {{"available", dataset.strokesOf(info.stroke, Split::Test).size()}};
            return entry;
        }
        const ClassSelection selection = selectClassSamples(dataset, info.stroke, selectionOptions);
        entry["train"] = {{"available", selection.availableTrain},
                          {"real", selection.realTrainCount()},
                          {"augmented", selection.augmentedTrainCount()},
                          {"images", selection.train.size()},
                          {"characters", distinctCharacters(selection.train)}};
        entry["test"] = {{"available", selection.availableTest},
                         {"images", selection.test.size()},
                         {"characters", distinctCharacters(selection.test)}};
        return entry;
    };
    nlohmann::ordered_json classes = nlohmann::ordered_json::array();
    nlohmann::ordered_json types = nlohmann::ordered_json::array();
    for (const StrokeClassInfo& info : strokeTypeTable()) {
        (isPaperClass(info.stroke) ? classes : types).push_back(entryFor(info));
    }
    report["classes"] = classes;
    report["types"] = types;

    if (options.has("--json")) {
        std::cout << report.dump(2) << "\n";
        return kExitSuccess;
    }
    std::cout << "Dataset: " << report["source"].get<std::string>() << " (format "
              << kDatasetFormatVersion << "), " << dataset.characters().size() << " characters, "
              << dataset.strokeCount() << " strokes\n";
    for (const auto& [key, value] : dataset.provenance()) {
        std::cout << "  " << key << ": " << value << "\n";
    }
    std::cout << "Training sets of " << selectionOptions.trainSize << " images, test sets of up to "
              << selectionOptions.testSize << " real strokes, seed " << selectionOptions.seed
              << "\n\n";
    std::cout << "class         train: available   real  augmented  images  chars"
                 " | test: available  images  chars | name\n";
    const auto printRow = [](const nlohmann::ordered_json& entry) {
        const auto& train = entry["train"];
        const auto& test = entry["test"];
        const auto count = [](const nlohmann::ordered_json& side, const char* key) {
            return side.contains(key) ? std::to_string(side[key].get<std::size_t>()) : "-";
        };
        std::cout << std::left << std::setw(14) << entry["id"].get<std::string>() << std::right
                  << std::setw(16) << count(train, "available") << std::setw(7)
                  << count(train, "real") << std::setw(11) << count(train, "augmented")
                  << std::setw(8) << count(train, "images") << std::setw(7)
                  << count(train, "characters") << " |" << std::setw(16) << count(test, "available")
                  << std::setw(8) << count(test, "images") << std::setw(7)
                  << count(test, "characters") << " | " << entry["hanzi"].get<std::string>() << " "
                  << entry["pinyin"].get<std::string>() << ", "
                  << entry["english"].get<std::string>();
        if (entry.contains("learnable") && !entry["learnable"].get<bool>()) {
            std::cout << " (too few to learn: written by " << entry["stand_in"].get<std::string>()
                      << ")";
        }
        std::cout << "\n";
    };
    for (const auto& entry : report["classes"]) {
        printRow(entry);
    }
    std::cout << "\nother stroke types (learnable with at least " << kMinimumLearningStrokes
              << " real training strokes)\n";
    for (const auto& entry : report["types"]) {
        printRow(entry);
    }
    return kExitSuccess;
}

std::string numbered(std::size_t index) {
    std::ostringstream name;
    name << std::setw(4) << std::setfill('0') << index << ".png";
    return name.str();
}

const std::string kExportIndexHeader =
    "class,split,file,character,stroke,augmented,rotation_deg,scale_x,scale_y,shear,"
    "thickness\n";

// `dataset export --out DIR` writes and replaces files throughout DIR: it takes a new or empty
// folder, or one an earlier export wrote (its index.csv begins with the export's header), and
// a place that can take files — before any image is rendered.
void checkExportFolder(const std::filesystem::path& out) {
    checkWritableFolder(out, "dataset export --out");
    std::error_code error;
    if (!std::filesystem::is_directory(out, error) || std::filesystem::is_empty(out, error)) {
        return;
    }
    std::string first(kExportIndexHeader.size(), '\0');
    std::ifstream(out / "index.csv", std::ios::binary).read(first.data(), first.size());
    if (first != kExportIndexHeader) {
        throw InputError("dataset export --out " + out.string() +
                         ": is a folder that is not empty and not an earlier export (it has no "
                         "index.csv written by `dataset export`); give a new or empty folder, "
                         "nothing there is touched");
    }
}

int datasetExport(const std::vector<std::string>& arguments) {
    const std::vector<OptionSpec> specs{
        {"--out", "DIR", "folder to write DIR/<class>/<split>/NNNN.png and DIR/index.csv into"},
        {"--class", "ID", "only this class or stroke type (default: the nine classes)", true},
        kDatasetOption};
    const std::optional<ParsedOptions> parsed =
        parseCommandLine(arguments, specs,
                         {"dataset export", "--out DIR [--class ID]… [--dataset FILE]",
                          "Writes every image of the training and test sets as the evaluator "
                          "sees it (28×28, white ink on black), a contact sheet of each set "
                          "(DIR/<class>/<split>-sheet.png), and DIR/index.csv naming each "
                          "image's source character, stroke and augmentation."});
    if (!parsed) {
        return kExitSuccess;
    }
    const ParsedOptions& options = *parsed;
    const std::filesystem::path out = options.required("--out");
    checkExportFolder(out);
    const std::vector<StrokeClass> classes = chooseClasses(options);
    StrokeDataset storage;
    const StrokeDataset& dataset = chooseDataset(options, storage);
    requireClassStrokes(dataset, classes, options.value("--dataset", "embedded"));

    std::ostringstream index;
    index << kExportIndexHeader;
    std::size_t written = 0;
    for (const StrokeClass stroke : classes) {
        const StrokeClassInfo& info = strokeClassInfo(stroke);
        const ClassSelection selection = selectClassSamples(dataset, stroke);
        for (const Split split : {Split::Train, Split::Test}) {
            const auto& samples = split == Split::Train ? selection.train : selection.test;
            const std::vector<GrayImage> images = renderSamples(dataset, samples);
            const std::filesystem::path folder =
                out / std::string(info.id) / std::string(splitName(split));
            for (std::size_t i = 0; i < images.size(); ++i) {
                writePngFile(images[i], folder / numbered(i));
                const SampleSpec& sample = samples[i];
                const Augmentation a = sample.augmentation.value_or(Augmentation{});
                index << info.id << "," << splitName(split) << "," << info.id << "/"
                      << splitName(split) << "/" << numbered(i) << ","
                      << dataset.character(sample.source).utf8() << "," << sample.source.stroke
                      << "," << (sample.augmentation ? 1 : 0) << "," << a.rotationDegrees << ","
                      << a.scaleX << "," << a.scaleY << "," << a.shear << "," << a.thickness
                      << "\n";
            }
            // A contact sheet per split, to look at a whole set at once.
            writePngFile(
                tileImages(images, 25, 2),
                out / std::string(info.id) / (std::string(splitName(split)) + "-sheet.png"));
            written += images.size();
            std::cerr << "dataset export: " << info.id << "/" << splitName(split) << ": "
                      << images.size() << " images\n";
        }
    }
    writeFileAtomically(out / "index.csv", index.str());
    std::cout << "wrote " << written << " images and index.csv to " << out.string() << "\n";
    return kExitSuccess;
}

int datasetBuild(const std::vector<std::string>& arguments) {
    const std::vector<OptionSpec> specs{
        {"--hanzi-writer-data", "DIR", "the hanzi-writer-data npm package folder"},
        {"--stroke-names", "FILE", "cnchar-order's stroke names, from tools/stroke-names.js"},
        {"--out", "FILE", "the dataset file to write (.csds)"}};
    const std::optional<ParsedOptions> parsed =
        parseCommandLine(arguments, specs,
                         {"dataset build", "--hanzi-writer-data DIR --stroke-names FILE --out FILE",
                          "Builds the stroke dataset from the pinned npm packages: every "
                          "character with as many cnchar names as strokes, each stroke in "
                          "one of the nine classes or another stroke type "
                          "(tools/rebuild-dataset.sh runs the whole chain). The output is "
                          "byte-for-byte reproducible."});
    if (!parsed) {
        return kExitSuccess;
    }
    const ParsedOptions& options = *parsed;
    // The output place first: a user's file or a place that cannot take it, before any work.
    checkDatasetOutput(options.required("--out"), "dataset build --out");
    const StrokeDataset dataset =
        buildDataset(options.required("--hanzi-writer-data"), options.required("--stroke-names"));
    saveDatasetFile(dataset, options.required("--out"));
    std::cout << "wrote " << dataset.characters().size() << " characters (" << dataset.strokeCount()
              << " strokes) to " << options.required("--out") << "\n";
    return kExitSuccess;
}

}  // namespace

std::vector<BatchCommand> datasetCommands() {
    return {
        {"dataset info", "classes, counts per split, provenance", datasetInfo},
        {"dataset export", "every training/test image as DIR/<class>/<split>/NNNN.png",
         datasetExport},
        {"dataset build", "rebuild the dataset file from the npm packages", datasetBuild},
    };
}

}  // namespace calligraphy::batch
