// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "evaluation/evaluator_training.h"
#include "learning/practice_log.h"
#include "learning/stroke_learner.h"

namespace calligraphy {

/// A studio project is a folder (our choice: plain files a user can also feed to `--batch`):
///
///   FOLDER/project.json           {"format": "calligraphy-studio-project", "version": 1,
///                                  "dataset": "embedded", "learn": {settings…},
///                                  "training": {"maxEpochs", "patience", "seed"},
///                                  "evaluators": [{"class", "file"}…],
///                                  "runs": [{"class", "file"}…]}
///   FOLDER/models/<class>.cae     the evaluators, as `--batch train-evaluator` writes them
///   FOLDER/runs/NN-<class>.checkpoint   each run's state, as `--batch learn` checkpoints it
///   FOLDER/practice.json          the students' practice (learning/practice_log.h), named by
///                                 project.json's optional "practice": {"file"}; a project saved
///                                 before it (or without practice) has none
///
/// No Qt: the studio (ui/session) calls these, and the fuzzer (tests/fuzz/fuzz_project_file)
/// reads project.json through the very same parser.

/// One file project.json names: a path relative to the project folder.
struct StudioProjectEntry {
    StrokeClass stroke = StrokeClass::Heng;
    std::string file;
};

/// What project.json itself holds.
struct StudioProjectManifest {
    LearnSettings learnSettings;      ///< the Evolution panel's settings
    TrainingOptions trainingOptions;  ///< the Evaluator panel's (maxEpochs, patience, seed)
    std::vector<StudioProjectEntry> evaluators;  ///< at most one per class
    std::vector<StudioProjectEntry> runs;
    std::string practiceFile;  ///< "" when the project keeps no practice
};

/// project.json's text (two-space indented, keys sorted). "learn" holds every learning setting
/// of core/settings_table.h by the last part of its key (`points`, `fitness`, `migration_interval`
/// …) but the checkpoint interval, which is not a run's. Seeds (up to 2^62) travel as decimal
/// text, since JSON numbers are doubles.
std::string studioProjectJson(const StudioProjectManifest& manifest);

/// Parses project.json (core/json_reading.h's limits: 16 MiB, 64 levels). InputError naming
/// `where` and the key for: not JSON, another "format" or "version", a missing key or one of
/// the wrong type, an integer that is not whole or out of range, settings outside
/// core/settings_table.h's ranges (what `learn` and `train-evaluator` accept), a seed that is not
/// a whole number in the table's range in decimal text, an unknown fitness, point order or
/// writer, an unknown class, a
/// second evaluator of one class, or a file that is not a plain relative path inside the
/// project folder (empty, absolute, containing ".." or a NUL). A project saved before "fitness"
/// was stored reads as the paper's fitness (the studio's only one then), one saved before the
/// islands as one population.
StudioProjectManifest parseStudioProjectJson(const std::string& text, const std::string& where);

/// Everything a studio project holds: the manifest's settings with the files' contents.
struct StudioProject {
    std::map<StrokeClass, std::shared_ptr<const std::vector<std::uint8_t>>> evaluators;  ///< .cae
    std::vector<LearnState> runs;
    LearnSettings learnSettings;
    TrainingOptions trainingOptions;
    std::vector<PracticeSession> practice;  ///< the Practice panel's sessions, oldest first
};

/// Writes the project into `folder` (created when missing): every file atomically and
/// project.json last, so an interrupted save leaves the previous project.json pointing at
/// complete files. Call from a worker thread (it encodes checkpoints and writes megabytes).
void writeStudioProject(const std::filesystem::path& folder, const StudioProject& project);

/// Reads and validates a project: parseStudioProjectJson, then every model and checkpoint it
/// names is read and decoded (their own validation), and each must hold the class its entry
/// names. InputError naming the file and the reason for anything missing or malformed.
StudioProject readStudioProject(const std::filesystem::path& folder);

}  // namespace calligraphy
