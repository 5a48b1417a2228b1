// SPDX-License-Identifier: Apache-2.0
// `--batch train-classifier`: the stroke-type classifier that says which stroke an image is
// trained on every stroke type of the dataset and generated fakes.

#include <filesystem>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>

#include "batch/batch_command.h"
#include "batch/batch_main.h"
#include "batch/common_options.h"
#include "core/atomic_file.h"
#include "core/settings_table.h"
#include "evaluation/stroke_type_classifier.h"
#include "learning/stroke_type_training.h"

namespace calligraphy::batch {

namespace fs = std::filesystem;

namespace {

std::string scorecardText(const StrokeTypeScorecard& card) {
    std::ostringstream text;
    text << std::fixed << std::setprecision(3) << "label,test_strokes,accuracy\n";
    for (std::size_t i = 0; i < card.labels.size(); ++i) {
        if (card.tested[i] > 0) {
            text << card.labels[i] << "," << card.tested[i] << ","
                 << card.accuracy(static_cast<int>(i)) << "\n";
        }
    }
    text << "fakes," << card.fakes << "," << card.falseAcceptRate() << "\n";
    return text.str();
}

int trainClassifier(const std::vector<std::string>& arguments) {
    const std::vector<OptionSpec> specs{
        {"--out", "MODELS", "folder for MODELS/stroke-types.cls and MODELS/stroke-types.csv"},
        settingOption(settings::kClassifierEpochs),
        settingOption(settings::kClassifierPerType),
        settingOption(settings::kClassifierFakes),
        settingOption(settings::kSeed),
        kDatasetOption};
    const std::optional<ParsedOptions> parsed = parseCommandLine(
        arguments, specs,
        {"train-classifier", "--out MODELS [--epochs N] [--per-type N] [--fakes N] [--seed S]",
         "Trains the stroke-type classifier — every stroke type of the dataset plus a "
         "'not-a-stroke' label learnt from generated loops, pairs of strokes, scribbles, "
         "over-long hooks and blobs — and writes MODELS/stroke-types.cls. Prints its accuracy on "
         "the test split's real strokes per type and its false-accept rate on fresh fakes, also "
         "saved as MODELS/stroke-types.csv."});
    if (!parsed) {
        return kExitSuccess;
    }
    const ParsedOptions& options = *parsed;
    const fs::path out = options.required("--out");
    checkWritableFolder(out, "train-classifier --out");
    StrokeTypeTrainingOptions training;
    training.epochs = static_cast<int>(options.integer(settings::kClassifierEpochs));
    training.perLabel = static_cast<std::size_t>(options.integer(settings::kClassifierPerType));
    training.fakes = static_cast<std::size_t>(options.integer(settings::kClassifierFakes));
    training.seed = static_cast<std::uint64_t>(options.integer(settings::kSeed));
    StrokeDataset storage;
    const StrokeDataset& dataset = chooseDataset(options, storage);
    StrokeTypeClassifier classifier =
        trainStrokeTypeClassifier(dataset, training, [](int epoch, int epochs, double accuracy) {
            std::cerr << "train-classifier: epoch " << epoch << "/" << epochs
                      << ": held-out accuracy " << std::fixed << std::setprecision(3) << accuracy
                      << "\n";
        });
    saveStrokeTypeClassifier(classifier, strokeTypeClassifierPath(out));
    const StrokeTypeScorecard card =
        scoreStrokeTypeClassifier(classifier, dataset, 200, 1200, training.seed);
    const std::string text = scorecardText(card);
    writeFileAtomically(out / "stroke-types.csv", text);
    std::cout << text << "threshold " << classifier.rejectThreshold() << " → "
              << strokeTypeClassifierPath(out).string() << "\n";
    return kExitSuccess;
}

}  // namespace

std::vector<BatchCommand> classifierCommands() {
    return {{"train-classifier",
             "train the stroke-type classifier (every stroke type + not-a-stroke): "
             "MODELS/stroke-types.cls",
             trainClassifier}};
}

}  // namespace calligraphy::batch
