// SPDX-License-Identifier: Apache-2.0
// `--batch train-evaluator` and `--batch score`: the stroke evaluators (§3.2), headless.

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "batch/batch_command.h"
#include "batch/batch_main.h"
#include "batch/common_options.h"
#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/image_grid.h"
#include "core/settings_table.h"
#include "evaluation/evaluator_training.h"
#include "evaluation/model_file.h"
#include "evaluation/verification.h"
#include "io/image_file.h"
#include "plot/box_plot.h"
#include "strokes/dataset_checks.h"
#include "strokes/image_import.h"
#include "strokes/training_sets.h"

namespace calligraphy::batch {

namespace fs = std::filesystem;

namespace {

std::string historyCsv(const TrainingRecord& record) {
    std::ostringstream csv;
    csv << "epoch,train_loss,validation_loss,seconds\n" << std::setprecision(8);
    for (const EpochRecord& epoch : record.history) {
        csv << epoch.epoch << "," << epoch.trainLoss << "," << epoch.validationLoss << ","
            << epoch.seconds << "\n";
    }
    return csv.str();
}

int trainEvaluators(const std::vector<std::string>& arguments) {
    const std::vector<OptionSpec> specs{
        {"--out", "MODELS", "folder for MODELS/<class>.cae and MODELS/<class>.history.csv"},
        {"--class", "ID", "train only this class or stroke type (default: the nine classes)", true},
        settingOption(settings::kEvaluatorEpochs),
        settingOption(settings::kEvaluatorBatch),
        settingOption(settings::kEvaluatorPatience),
        settingOption(settings::kSeed),
        kDatasetOption};
    const std::optional<ParsedOptions> parsed =
        parseCommandLine(arguments, specs,
                         {"train-evaluator", "--out MODELS [--class ID]… [--epochs N] [--seed S]",
                          "Trains the convolutional auto-encoder of each class on that class's 500 "
                          "training images (10 % held out for early stopping), and writes "
                          "MODELS/<class>.cae with its loss history."});
    if (!parsed) {
        return kExitSuccess;
    }
    const ParsedOptions& options = *parsed;
    const fs::path out = options.required("--out");
    checkWritableFolder(out, "train-evaluator --out");
    TrainingOptions training;
    training.maxEpochs = static_cast<int>(options.integer(settings::kEvaluatorEpochs));
    training.batchSize = static_cast<int>(options.integer(settings::kEvaluatorBatch));
    training.patience = static_cast<int>(options.integer(settings::kEvaluatorPatience));
    training.seed = static_cast<std::uint64_t>(options.integer(settings::kSeed));
    const std::vector<StrokeClass> classes = chooseClasses(options);
    StrokeDataset storage;
    const StrokeDataset& dataset = chooseDataset(options, storage);
    requireClassStrokes(dataset, classes, options.value("--dataset", "embedded"));

    for (const StrokeClass stroke : classes) {
        const std::string id(strokeClassInfo(stroke).id);
        const std::vector<GrayImage> images =
            renderSamples(dataset, selectClassSamples(dataset, stroke).train);
        StrokeEvaluator evaluator(stroke);
        trainEvaluator(evaluator, images, training,
                       {nullptr, [&](const EpochRecord& epoch) {
                            std::cerr << "train-evaluator: " << id << " epoch " << epoch.epoch
                                      << "/" << training.maxEpochs << ": train " << std::fixed
                                      << std::setprecision(3) << epoch.trainLoss << ", validation "
                                      << epoch.validationLoss << " (" << std::setprecision(1)
                                      << epoch.seconds << " s)\n";
                            return true;
                        }});
        TrainingRecord& record = evaluator.training();
        record.datasetSource =
            options.value("--dataset", "embedded") + " (" + outlineProvenance(dataset) + ")";
        saveEvaluator(evaluator, evaluatorPath(out, stroke));
        writeFileAtomically(out / (id + ".history.csv"), historyCsv(record));
        std::cout << id << ": " << record.epochsRun << " epochs, best " << record.bestEpoch
                  << ", validation loss " << std::fixed << std::setprecision(4)
                  << record.history[static_cast<std::size_t>(record.bestEpoch - 1)].validationLoss
                  << " → " << evaluatorPath(out, stroke).string() << "\n";
    }
    return kExitSuccess;
}

bool isImageFile(const fs::path& path) {
    std::string extension = path.extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return extension == ".png" || extension == ".jpg" || extension == ".jpeg";
}

// Files named directly are taken whatever their extension (the decoder decides); folders are
// searched recursively for PNG and JPEG files, in sorted order.
std::vector<fs::path> collectImages(const std::vector<std::string>& inputs) {
    std::vector<fs::path> files;
    for (const std::string& input : inputs) {
        std::error_code error;
        if (fs::is_directory(input, error)) {
            std::vector<fs::path> found;
            for (auto it = fs::recursive_directory_iterator(input, error);
                 !error && it != fs::recursive_directory_iterator(); it.increment(error)) {
                std::error_code entryError;
                if (it->is_regular_file(entryError) && isImageFile(it->path())) {
                    found.push_back(it->path());
                }
            }
            if (error) {
                throw InputError("score: " + input +
                                 ": cannot search the folder: " + error.message());
            }
            // A folder with nothing to score is a mistake, not an empty result.
            if (found.empty()) {
                throw InputError("score: " + input +
                                 ": holds no PNG or JPEG image (.png, .jpg, .jpeg; searched "
                                 "with its subfolders, links to folders not followed)");
            }
            std::sort(found.begin(), found.end());
            files.insert(files.end(), found.begin(), found.end());
        } else {
            files.emplace_back(input);
        }
    }
    return files;
}

std::string csvField(const std::string& text) {
    if (text.find_first_of(",\"\n") == std::string::npos) {
        return text;
    }
    std::string quoted = "\"";
    for (const char c : text) {
        quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
    }
    return quoted + "\"";
}

int scoreImages(const std::vector<std::string>& arguments) {
    const std::vector<OptionSpec> specs{
        kEvaluatorsOption,
        {"--class", "ID", "score against this class's evaluator", true},
        {"--csv", "OUT", "where to write path,class,score"}};
    const std::optional<ParsedOptions> parsed =
        parseCommandLine(arguments, specs,
                         {"score", "--models MODELS --class ID… --csv OUT FILE_OR_DIR…",
                          "Scores images (PNG/JPEG of any size, black-on-white or white-on-black; "
                          "folders are searched recursively) with the Eq. 10 score of a class's "
                          "evaluator, after the same normalisation as the dataset. Images that "
                          "cannot be read are reported and skipped (exit status 2)."},
                         Positional::Accepted);
    if (!parsed) {
        return kExitSuccess;
    }
    const ParsedOptions& options = *parsed;
    const fs::path models = options.required("--models");
    const fs::path csvPath = options.required("--csv");
    if (!options.has("--class")) {
        throw InputError("score: missing required option --class");
    }
    const std::vector<StrokeClass> classes = chooseClasses(options);
    if (options.positional().empty()) {
        throw InputError("score: no images given (FILE_OR_DIR…)");
    }
    const std::vector<fs::path> files = collectImages(options.positional());
    checkWritableFile(csvPath, "score --csv");
    std::vector<StrokeEvaluator> evaluators;
    for (const StrokeClass stroke : classes) {
        evaluators.push_back(loadEvaluatorFor(evaluatorPath(models, stroke), stroke));
    }

    std::vector<fs::path> scoredFiles;
    std::vector<GrayImage> images;
    std::vector<std::string> failures;
    for (const fs::path& file : files) {
        try {
            images.push_back(importStrokeImage(file));
            scoredFiles.push_back(file);
        } catch (const InputError& error) {
            failures.push_back(error.what());
        }
    }
    std::ostringstream csv;
    csv << "path,class,score\n" << std::fixed << std::setprecision(6);
    for (StrokeEvaluator& evaluator : evaluators) {
        const std::vector<double> scores = evaluator.score(images);
        for (std::size_t i = 0; i < scores.size(); ++i) {
            csv << csvField(scoredFiles[i].string()) << ","
                << strokeClassInfo(evaluator.strokeClass()).id << "," << scores[i] << "\n";
        }
    }
    writeFileAtomically(csvPath, csv.str());
    std::cerr << "score: " << images.size() << " images × " << evaluators.size() << " classes → "
              << csvPath.string() << "\n";
    if (!failures.empty()) {
        for (std::size_t i = 0; i + 1 < failures.size(); ++i) {
            std::cerr << "score: skipped " << failures[i] << "\n";
        }
        throw InputError("score: " + std::to_string(failures.size()) + " of " +
                         std::to_string(files.size()) +
                         " inputs could not be scored; last: " + failures.back());
    }
    return kExitSuccess;
}

void writeVerificationFiles(const ClassVerification& verification, const StrokeDataset& dataset,
                            const fs::path& folder) {
    std::ostringstream csv;
    csv << "index,grade,kind,character,stroke,score\n" << std::fixed << std::setprecision(6);
    std::array<std::vector<GrayImage>, 3> sheets;
    for (std::size_t i = 0; i < verification.strokes.size(); ++i) {
        const GradedStroke& stroke = verification.strokes[i];
        const bool synthetic = stroke.kind == "blob" || stroke.kind == "scribble";
        csv << i << "," << gradeName(stroke.grade) << "," << stroke.kind << ","
            << (synthetic ? "" : dataset.character(stroke.source).utf8()) << ","
            << (synthetic ? "" : std::to_string(stroke.source.stroke)) << ","
            << verification.scores[i] << "\n";
        sheets[static_cast<std::size_t>(stroke.grade)].push_back(stroke.image);
    }
    writeFileAtomically(folder / "scores.csv", csv.str());
    for (std::size_t g = 0; g < 3; ++g) {
        writePngFile(tileImages(sheets[g], 20, 2),
                     folder / (std::string(gradeName(static_cast<Grade>(g))) + "-sheet.png"));
    }
}

BoxPlotPanel boxPlotPanel(const ClassVerification& verification) {
    const StrokeClassInfo& info = strokeClassInfo(verification.stroke);
    std::ostringstream title;
    title << info.english << "  (AUC " << std::fixed << std::setprecision(3)
          << verification.aucGoodVsPoor << ")";
    return {title.str(),
            {"Poor", "Acceptable", "Good"},
            {verification.byGrade[0], verification.byGrade[1], verification.byGrade[2]}};
}

int evaluateEvaluators(const std::vector<std::string>& arguments) {
    const std::vector<OptionSpec> specs{
        kEvaluatorsOption,
        {"--out", "DIR", "folder for the scores, summary and box plots"},
        {"--class", "ID", "only this class or stroke type (default: the nine classes)", true},
        {"--seed", "S", "seed of the graded-stroke distortions (default 20190610)"},
        kDatasetOption};
    const std::optional<ParsedOptions> parsed = parseCommandLine(
        arguments, specs,
        {"evaluate", "--models MODELS --out DIR [--class ID]…",
         "The paper's §4.2 verification (Fig. 6): scores graded test strokes of "
         "each class (good = real test strokes; acceptable = moderately warped, "
         "thickened or bent ones; poor = strongly distorted, truncated, broken, "
         "blobs, scribbles and other classes' strokes) and writes per class "
         "DIR/<class>/scores.csv and contact sheets of each grade, and "
         "DIR/summary.csv, DIR/summary.json and DIR/box_plots.png (medians, AUC of "
         "good vs poor, Spearman's rho)."});
    if (!parsed) {
        return kExitSuccess;
    }
    const ParsedOptions& options = *parsed;
    const fs::path models = options.required("--models");
    const fs::path out = options.required("--out");
    checkWritableFolder(out, "evaluate --out");
    const auto seed = static_cast<std::uint64_t>(options.integer("--seed", 20190610, 0, 1L << 62));
    const std::vector<StrokeClass> classes = chooseClasses(options);
    StrokeDataset storage;
    const StrokeDataset& dataset = chooseDataset(options, storage);
    requireClassStrokes(dataset, classes, options.value("--dataset", "embedded"));

    std::vector<BoxPlotPanel> panels;
    nlohmann::ordered_json summary = nlohmann::ordered_json::array();
    std::ostringstream csv;
    csv << "class,good,acceptable,poor,median_poor,median_acceptable,median_good,auc_good_vs_poor,"
           "spearman,"
           "meets_target\n"
        << std::fixed << std::setprecision(4);
    std::cout << "class          n   median poor  acceptable    good     AUC   rho\n";
    for (const StrokeClass stroke : classes) {
        StrokeEvaluator evaluator = loadEvaluatorFor(evaluatorPath(models, stroke), stroke);
        const ClassVerification verification = verifyEvaluator(evaluator, dataset, seed);
        const std::string id(strokeClassInfo(stroke).id);
        writeVerificationFiles(verification, dataset, out / id);
        writeBoxPlotPng({boxPlotPanel(verification)}, 1, id, out / id / "box_plot.png");
        panels.push_back(boxPlotPanel(verification));
        const auto& g = verification.byGrade;
        csv << id << "," << g[2].size() << "," << g[1].size() << "," << g[0].size() << ","
            << verification.medians[0] << "," << verification.medians[1] << ","
            << verification.medians[2] << "," << verification.aucGoodVsPoor << ","
            << verification.spearman << "," << (verification.meetsTarget() ? "yes" : "no") << "\n";
        summary.push_back(
            {{"class", id},
             {"counts",
              {{"poor", g[0].size()}, {"acceptable", g[1].size()}, {"good", g[2].size()}}},
             {"medians",
              {{"poor", verification.medians[0]},
               {"acceptable", verification.medians[1]},
               {"good", verification.medians[2]}}},
             {"auc_good_vs_poor", verification.aucGoodVsPoor},
             {"spearman", verification.spearman},
             {"meets_target", verification.meetsTarget()}});
        std::cout << std::left << std::setw(13) << id << std::right << std::setw(4)
                  << verification.scores.size() << std::fixed << std::setprecision(3)
                  << std::setw(13) << verification.medians[0] << std::setw(12)
                  << verification.medians[1] << std::setw(8) << verification.medians[2]
                  << std::setw(8) << verification.aucGoodVsPoor << std::setw(6)
                  << std::setprecision(2) << verification.spearman
                  << (verification.meetsTarget() ? "" : "   (misses the target)") << "\n";
        std::cerr << "evaluate: " << id << " done\n";
    }
    writeFileAtomically(out / "summary.csv", csv.str());
    writeFileAtomically(out / "summary.json", summary.dump(2) + "\n");
    writeBoxPlotPng(panels, 3, "Scores of graded test strokes (cf. the paper's Fig. 6)",
                    out / "box_plots.png");
    return kExitSuccess;
}

}  // namespace

std::vector<BatchCommand> evaluatorCommands() {
    return {
        {"train-evaluator", "train the CAE of each class: MODELS/<class>.cae", trainEvaluators},
        {"score", "score any PNG/JPEG images with a class's evaluator: path,class,score",
         scoreImages},
        {"evaluate", "the paper's §4.2 verification: graded strokes, AUC, box plots (Fig. 6)",
         evaluateEvaluators},
    };
}

}  // namespace calligraphy::batch
