// SPDX-License-Identifier: Apache-2.0
// `--batch grade` and `--batch grade-text`: a student's stroke or character graded — against
// the character's medians (right stroke, right way, right order) and, with the models, how good
// the brushwork is (Eq. 10 score and its percentile among real strokes, the classifier's
// reading). One engine implementation (engine/grading/) serves these and the studio.

#include <filesystem>
#include <initializer_list>
#include <iostream>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "batch/batch_command.h"
#include "batch/batch_main.h"
#include "batch/command_line.h"
#include "batch/common_options.h"
#include "characters/character_text.h"
#include "core/errors.h"
#include "evaluation/model_file.h"
#include "grading/grade_json.h"
#include "grading/grading_models.h"
#include "grading/stroke_grade.h"
#include "pipeline/run_folder_contents.h"
#include "robot/stroke_writer.h"
#include "strokes/image_import.h"
#include "trajectory/trajectory_json.h"

namespace calligraphy::batch {

namespace {

namespace fs = std::filesystem;
using grading::GradingModels;

const OptionSpec kModelsOption{
    "--models", "RUN_OR_MODELS",
    "a folder of models (<class>.cae, stroke-types.cls: `train-evaluator --out`, "
    "`train-classifier --out`) or a `run --out` folder (its evaluator cache is used)"};

// Both commands' options: the models first, the dataset last, their own between.
std::vector<OptionSpec> gradingOptions(std::initializer_list<OptionSpec> own) {
    std::vector<OptionSpec> specs{kModelsOption};
    specs.insert(specs.end(), own);
    specs.push_back(kDatasetOption);
    return specs;
}

// A models folder holds a classifier or an evaluator of some type, under the names
// `train-classifier --out` and `train-evaluator --out` give them.
bool holdsModels(const fs::path& folder) {
    if (fs::exists(strokeTypeClassifierPath(folder))) {
        return true;
    }
    for (const StrokeClassInfo& info : strokeTypeTable()) {
        if (fs::exists(evaluatorPath(folder, info.stroke))) {
            return true;
        }
    }
    return false;
}

// A models folder as it is, or the evaluator cache a `run` folder used (the classifier lives
// beside its evaluators there).
GradingModels loadModels(const StrokeDataset& dataset, const fs::path& given) {
    if (!fs::is_directory(given)) {
        throw InputError("--models " + given.string() + ": not a folder");
    }
    if (holdsModels(given)) {
        return GradingModels::loadFolder(dataset, given);
    }
    const RunFolderContents contents = readRunFolder(given);
    if (contents.evaluators.empty()) {
        throw InputError("--models " + given.string() +
                         ": a run folder without evaluators (a `learn` folder has none; give the "
                         "models folder `learn --models` used)");
    }
    return GradingModels::loadFolder(dataset, contents.evaluators.begin()->second.parent_path());
}

int gradeStroke(const std::vector<std::string>& arguments) {
    const std::vector<OptionSpec> specs = gradingOptions(
        {{"--class", "ID", "the stroke class or type it is meant to be"},
         {"--trajectory", "FILE.json",
          "a trajectory file (the `write` format: stroke frame, pressure 0–5), written with the "
          "robot"},
         {"--image", "FILE.png", "a picture of the stroke (PNG/JPEG, either polarity)"},
         {"--writer", "KIND", "for --trajectory: kinematic (default) or simulated"}});
    const std::optional<ParsedOptions> parsed = parseCommandLine(
        arguments, specs,
        {"grade",
         "--models RUN_OR_MODELS --class ID (--trajectory FILE.json | --image FILE.png) "
         "[--writer kinematic|simulated]",
         "Grades one stroke's brushwork: its type's Eq. 10 score, the score's percentile among "
         "the type's real test strokes, and the stroke-type classifier's reading. Prints one "
         "JSON object on stdout: {\"type\", \"accepted\", \"problem\", \"hint\", \"brushwork\": "
         "{\"score\", \"percentile\", \"reference_strokes\", \"reading\"}} (format in "
         "engine/grading/grade_json.h). A stroke within a character, against its median, is "
         "`grade-text`'s."});
    if (!parsed) {
        return kExitSuccess;
    }
    const ParsedOptions& options = *parsed;
    const StrokeClass type = parseStrokeClass(options.required("--class"));
    if (options.has("--trajectory") == options.has("--image")) {
        throw InputError("grade: give one of --trajectory FILE.json and --image FILE.png");
    }
    StrokeDataset storage;
    const StrokeDataset& dataset = chooseDataset(options, storage);
    GradingModels models = loadModels(dataset, options.required("--models"));
    if (!models.evaluator(type) &&
        (!models.classifier() || models.classifier()->labelsOf(type).empty())) {
        throw InputError("grade: " + options.required("--models") +
                         " has no evaluator and no classifier label for " + strokeClassId(type));
    }
    GrayImage image;
    if (options.has("--trajectory")) {
        const StrokeTrajectory trajectory = readTrajectoryFile(options.required("--trajectory"));
        const auto writer =
            makeStrokeWriter(writerKindFromName(options.value("--writer", "kinematic")));
        const WrittenStroke written = writer->write(trajectory, 1);
        if (written.blank) {
            throw InputError("grade: " + options.required("--trajectory") +
                             " leaves no ink (every pressure is 0)");
        }
        image = written.scored;
    } else {
        if (options.has("--writer")) {
            throw InputError("grade: --writer is for --trajectory, not --image");
        }
        image = importStrokeImage(options.required("--image"));
    }
    const grading::BrushworkGrade grade = grading::gradeBrushworkImage(image, type, &models);
    std::string hint;
    const grading::BrushProblem problem = grading::brushworkVerdict(grade, {}, type, hint);
    if (problem == grading::BrushProblem::None) {
        hint = "good: it reads as " + std::string(strokeClassInfo(type).hanzi) +
               (grade.percentile ? " and scores like the real strokes" : "");
    }
    std::cout << grading::brushworkGradeJson(grade, type, problem == grading::BrushProblem::None,
                                             std::string(grading::brushProblemId(problem)), hint, 2)
              << "\n";
    return kExitSuccess;
}

int gradeText(const std::vector<std::string>& arguments) {
    const std::vector<OptionSpec> specs = gradingOptions(
        {{"--text", "TEXT", "the characters written (UTF-8, as in the file, in order)"},
         {"--strokes", "FILE.json",
          "the strokes as written (format in engine/grading/grade_json.h; example: "
          "resources/examples/yong_strokes.json)"},
         {"--no-order", "", "do not check the strokes against the character's later strokes"}});
    const std::optional<ParsedOptions> parsed = parseCommandLine(
        arguments, specs,
        {"grade-text", "--models RUN_OR_MODELS --text TEXT --strokes FILE.json [--no-order]",
         "Grades written characters stroke by stroke, in order: each stroke against its median "
         "in the character (start and end, direction, shape, length, hook, order) and, with the "
         "models, its brushwork (written with the robot's brush: Eq. 10 score, percentile among "
         "real test strokes, the classifier's reading). Prints one JSON object on stdout: "
         "{\"text\", \"accepted\", \"characters\": [{\"character\", \"accepted\", "
         "\"accepted_strokes\", \"mean_score\", …, \"strokes\": [{\"stroke\", \"accepted\", "
         "\"problem\", \"hint\", \"median\", \"brushwork\"}]}]}. Exit status 2 for a file that "
         "is not in the format, strokes of another character or another count, or a stroke "
         "that is not one (empty, one point, NaN, more than 100,000 points)."});
    if (!parsed) {
        return kExitSuccess;
    }
    const ParsedOptions& options = *parsed;
    StrokeDataset storage;
    const StrokeDataset& dataset = chooseDataset(options, storage);
    const std::vector<std::uint32_t> characters =
        parseCharacterText(dataset, options.required("--text"));
    const std::vector<grading::WrittenCharacter> written =
        grading::readWrittenStrokesFile(options.required("--strokes"));
    if (written.size() != characters.size()) {
        throw InputError("grade-text: " + options.required("--strokes") + " holds " +
                         std::to_string(written.size()) + " character(s); --text has " +
                         std::to_string(characters.size()));
    }
    GradingModels models = loadModels(dataset, options.required("--models"));
    grading::GradeRules rules;
    rules.quiz.checkOrder = !options.has("--no-order");
    nlohmann::ordered_json result;
    result["text"] = options.required("--text");
    nlohmann::ordered_json graded = nlohmann::ordered_json::array();
    bool allAccepted = true;
    for (std::size_t i = 0; i < characters.size(); ++i) {
        const CharacterRecord& character = dataset.characters()[characters[i]];
        const std::string where =
            "grade-text: " + options.required("--strokes") + ", character " + std::to_string(i + 1);
        if (!written[i].character.empty() && written[i].character != character.utf8()) {
            throw InputError(where + " is " + written[i].character + ", not " + character.utf8() +
                             " of --text");
        }
        try {
            const grading::CharacterGrade grade = grading::gradeCharacter(
                written[i].strokes, character, &models, defaultWritingSetup(), rules);
            allAccepted = allAccepted && grade.accepted;
            graded.push_back(nlohmann::ordered_json::parse(grading::characterGradeJson(grade)));
        } catch (const InputError& error) {
            throw InputError(where + " (" + character.utf8() + "): " + error.what());
        }
        std::cerr << "grade-text: " << character.utf8() << " graded\n";
    }
    result["accepted"] = allAccepted;
    result["characters"] = graded;
    std::cout << result.dump(2) << "\n";
    return kExitSuccess;
}

}  // namespace

std::vector<BatchCommand> gradingCommands() {
    return {
        {"grade-text",
         "grades written characters stroke by stroke (median, order, brushwork): JSON", gradeText},
        {"grade", "grades one stroke's brushwork (score, percentile, classifier): JSON",
         gradeStroke}};
}

}  // namespace calligraphy::batch
