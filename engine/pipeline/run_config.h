// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "core/settings_table.h"
#include "learning/stroke_fitness.h"
#include "learning/stroke_learner.h"
#include "robot/stroke_writer.h"
#include "strokes/stroke_class.h"
#include "trajectory/stroke_trajectory.h"

namespace calligraphy {

/// The main job's configuration (`--batch run --config FILE`), a JSON object. Every key is
/// optional and takes the default below; an unknown key, a value of the wrong type or out of
/// range is an InputError naming the key, e.g.
///   config quick.json: "learning.population" must be an integer in 4 … 100000, got 2
///
/// key                          type            range                   default
/// format                       string          "calligraphy-run-config"
/// version                      integer         1                       1
/// description                  string          any (for people)        ""
/// classes                      "all" or array  of distinct class ids   "all" (the nine)
/// dataset                      string          "embedded" or a .csds   "embedded"
///                                              path (relative: to the config file's folder)
/// evaluator.cache              string          a folder, "" = DIR/evaluators   ""
/// characters.text              string          characters of the data  "永和九年岁在癸丑"
/// report.title                 string          any                     "Calligraphy Studio — …"
/// and every row of core/settings_table.h (seed, evaluator.*, classifier.*, verification.*,
/// learning.*, gallery.*, render.*, characters.*, report.ink_on_paper, practice.*), whose defaults
/// the structs below take.
struct EvaluatorConfig {
    int epochs = static_cast<int>(settings::kEvaluatorEpochs.integerDefault);
    int batch = static_cast<int>(settings::kEvaluatorBatch.integerDefault);
    int patience = static_cast<int>(settings::kEvaluatorPatience.integerDefault);
    double learningRate = settings::kEvaluatorLearningRate.numberDefault;
    double validationFraction = settings::kEvaluatorValidationFraction.numberDefault;
    std::string cache;  ///< "" = DIR/evaluators
};

struct ClassifierConfig {
    int epochs = static_cast<int>(settings::kClassifierEpochs.integerDefault);
    int perType = static_cast<int>(settings::kClassifierPerType.integerDefault);
    int fakes = static_cast<int>(settings::kClassifierFakes.integerDefault);
};

struct VerificationConfig {
    int strokesPerGrade = static_cast<int>(settings::kVerificationStrokesPerGrade.integerDefault);
    std::uint64_t seed = static_cast<std::uint64_t>(settings::kVerificationSeed.integerDefault);
};

struct LearningConfig {
    int points = static_cast<int>(settings::kPoints.integerDefault);
    int population = static_cast<int>(settings::kPopulation.integerDefault);
    int generations = static_cast<int>(settings::kGenerations.integerDefault);
    int samples = static_cast<int>(settings::kSamples.integerDefault);
    double F = settings::kF.numberDefault;
    double Cr = settings::kCr.numberDefault;
    WriterKind writer = WriterKind::Kinematic;  // the rows' first choices (settings_table_test)
    PointOrder order = PointOrder::AsGiven;
    FitnessKind fitness = FitnessKind::Class;
    int islands = static_cast<int>(settings::kIslands.integerDefault);
    int migrationInterval = static_cast<int>(settings::kMigrationInterval.integerDefault);
    int checkpointEvery = static_cast<int>(settings::kCheckpointEvery.integerDefault);
};

struct GalleryConfig {
    int count = static_cast<int>(settings::kGalleryCount.integerDefault);
    int styles = static_cast<int>(settings::kGalleryStyles.integerDefault);
};

struct RenderConfig {
    bool enabled = settings::kRenderEnabled.booleanDefault;
    int width = static_cast<int>(settings::kRenderWidth.integerDefault);
    int height = static_cast<int>(settings::kRenderHeight.integerDefault);
    double moment = settings::kRenderMoment.numberDefault;
};

/// The showcase line of the report's characters section: the opening of Wang Xizhi's
/// 兰亭集序 (Preface to the Orchid Pavilion Poems, 353), the most copied work of calligraphy.
inline constexpr const char* kDefaultShowcaseText = "永和九年岁在癸丑";

struct CharactersConfig {
    bool enabled = settings::kCharactersEnabled.booleanDefault;
    std::string text = kDefaultShowcaseText;  ///< written placed and refined in the report
    bool refine = settings::kCharactersRefine.booleanDefault;  ///< the benchmark set too
};

struct ReportConfig {
    std::string title = "Calligraphy Studio — a robot learns the nine basic strokes";
    bool inkOnPaper = settings::kReportInkOnPaper.booleanDefault;
};

/// The studio's practice sheet; the main job does not read it (core/settings_table.h).
struct PracticeConfig {
    int missesBeforeHint = static_cast<int>(settings::kPracticeMissesBeforeHint.integerDefault);
};

struct RunConfig {
    std::string description;
    std::vector<StrokeClass> classes;  ///< classes or types, in the table's order; never empty
    std::uint64_t seed = static_cast<std::uint64_t>(settings::kSeed.integerDefault);
    /// "embedded" or an absolute path (a relative one is resolved when the file is read).
    std::string dataset = "embedded";
    EvaluatorConfig evaluator;
    ClassifierConfig classifier;
    VerificationConfig verification;
    LearningConfig learning;
    GalleryConfig gallery;
    RenderConfig render;
    CharactersConfig characters;
    ReportConfig report;
    PracticeConfig practice;

    RunConfig();  ///< all nine classes, the defaults above
};

/// Parses and validates a configuration. `source` names it in errors ("config quick.json");
/// relative paths in it are resolved against `baseFolder`.
RunConfig parseRunConfig(const std::string& text, const std::string& source,
                         const std::filesystem::path& baseFolder);

/// Reads FILE; InputError naming it when it is missing or bad.
RunConfig loadRunConfig(const std::filesystem::path& file);

/// The presets shipped in resources/config/ (compiled in): "quick", "paper" and "characters"
/// (every learnable stroke type at the quick settings).
/// InputError listing them for another name.
RunConfig presetRunConfig(std::string_view name);
std::vector<std::string> presetNames();
/// The preset file's text, as shipped.
std::string presetRunConfigText(std::string_view name);

/// Every key with its value, canonical (keys in the order above): DIR/config.json, and what
/// --resume compares.
std::string runConfigJson(const RunConfig& config);

/// The settings `stroke` learns with under `config` (its learning section and seed): the one
/// place the main job, its tasks and the run command's memory check take them from.
LearnSettings learnSettingsFor(const RunConfig& config, StrokeClass stroke);

/// The first key (dotted) whose value differs between two configurations, or "" when equal.
std::string firstConfigDifference(const RunConfig& a, const RunConfig& b);

}  // namespace calligraphy
