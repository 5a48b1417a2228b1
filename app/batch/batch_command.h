// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace calligraphy::batch {

/// A batch command: its words ("dataset info"), a one-line summary for the overview, and its
/// entry point, which receives the arguments after the command words (including --help) and
/// returns the exit status. It throws InputError for bad input.
struct BatchCommand {
    std::string words;
    std::string summary;
    std::function<int(const std::vector<std::string>&)> run;
};

std::vector<BatchCommand> datasetCommands();
/// `train-evaluator`, `score` and `evaluate` (app/batch/evaluator_commands.cpp).
std::vector<BatchCommand> evaluatorCommands();
/// `train-classifier` (app/batch/classifier_command.cpp): the stroke-type classifier.
std::vector<BatchCommand> classifierCommands();
/// `write` (app/batch/write_command.cpp): the robot writes a trajectory file.
std::vector<BatchCommand> robotCommands();
/// `learn` (app/batch/learn_command.cpp): Algorithm 1, the stroke learner.
std::vector<BatchCommand> learningCommands();
/// `render` and `export video` (app/batch/render_commands.cpp): the 3D scene through OSMesa.
std::vector<BatchCommand> renderCommands();
/// `export gallery|trajectory|joints|program` (app/batch/export_commands.cpp).
std::vector<BatchCommand> exportCommands();
/// `calibrate …` (app/batch/calibrate_command.cpp): brush calibration.
std::vector<BatchCommand> calibrationCommands();
/// `write-text` and `character-benchmark` (app/batch/character_commands.cpp): whole characters.
std::vector<BatchCommand> characterCommands();
/// `grade` and `grade-text` (app/batch/grade_command.cpp): a student's strokes graded.
std::vector<BatchCommand> gradingCommands();
/// `run` (app/batch/run_command.cpp): the main job, the whole pipeline with its report.
std::vector<BatchCommand> pipelineCommands();

}  // namespace calligraphy::batch
