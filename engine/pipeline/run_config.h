#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "learning/stroke_fitness.h"
#include "robot/stroke_writer.h"
#include "strokes/stroke_class.h"
#include "trajectory/stroke_trajectory.h"

namespace calligraphy {

/// The main job's configuration (`--batch run --config FILE`), a JSON object. Every key is
/// optional and takes the default below; an unknown key, a value of the wrong type or out of
/// range is an InputError naming the key, e.g.
///   config quick.json: "learning.population" must be an integer ≥ 4, got 2
///
/// key                          type            range                   default
/// format                       string          "calligraphy-run-config"
/// version                      integer         1                       1
/// description                  string          any (for people)        ""
/// classes                      "all" or array  of distinct class ids   "all" (the nine)
/// seed                         integer         0 … 2^62                1  (evaluator training
///                                                                         and learning)
/// dataset                      string          "embedded" or a .csds   "embedded"
///                                              path (relative: to the config file's folder)
/// evaluator.epochs             integer         1 … 100000              40 (at most; early stop)
/// evaluator.batch              integer         1 … 4096                64 (images per Adam step)
/// evaluator.patience           integer         1 … 100000              6
/// evaluator.learning_rate      number          (0, 1]                  0.001
/// evaluator.validation_fraction number         (0, 0.5]                0.1
/// evaluator.cache              string          a folder, "" = DIR/evaluators   ""
/// verification.strokes_per_grade integer       5 … 100                 100 (the paper's 100)
/// verification.seed            integer         0 … 2^62                20190610
/// learning.points              integer         2 … 32                  6  (T)
/// learning.population          integer         4 … 100000              60 (Np)
/// learning.generations         integer         1 … 100000000           2000 (G)
/// learning.samples             integer         1 … 1000                8  (l)
/// learning.F                   number          (0, 2]                  0.9
/// learning.Cr                  number          [0, 1]                  0.6
/// learning.writer              string          kinematic | simulated   kinematic
/// learning.order               string          as-given | sorted-xy    as-given
/// learning.fitness             string          class | paper           class (issue 13; paper =
///                                                                         the paper's Eq. 14)
/// learning.checkpoint_every    integer         1 … 100000000           50
/// gallery.count                integer         4 … 400                 25 (Fig. 10)
/// gallery.styles               integer         2 … 5                   2  (Fig. 11 variants)
/// render.enabled               boolean                                 true
/// render.width, render.height  integer         64 … 4096               960 × 540
/// render.moment                number          [0, 1]                  0.6 (fraction of the
///                                                                         writing shown)
/// report.title                 string          any                     "Calligraphy Studio — …"
/// report.ink_on_paper          boolean         show stroke images as   true
///                                              black ink on white (false: white on black,
///                                              as scored)
struct EvaluatorConfig {
    int epochs = 40;
    int batch = 64;
    int patience = 6;
    double learningRate = 1e-3;
    double validationFraction = 0.1;
    std::string cache;  ///< "" = DIR/evaluators
};

/// classifier.epochs            integer         1 … 1000                8
/// classifier.per_type          integer         10 … 5000               240 (real strokes per type)
/// classifier.fakes             integer         60 … 100000             2800 (generated negatives)
struct ClassifierConfig {
    int epochs = 8;
    int perType = 240;
    int fakes = 2800;
};

struct VerificationConfig {
    int strokesPerGrade = 100;
    std::uint64_t seed = 20190610;
};

struct LearningConfig {
    int points = 6;
    int population = 60;
    int generations = 2000;
    int samples = 8;
    double F = 0.9;
    double Cr = 0.6;
    WriterKind writer = WriterKind::Kinematic;
    PointOrder order = PointOrder::AsGiven;
    FitnessKind fitness = FitnessKind::Class;
    int checkpointEvery = 50;
};

struct GalleryConfig {
    int count = 25;
    int styles = 2;
};

struct RenderConfig {
    bool enabled = true;
    int width = 960;
    int height = 540;
    double moment = 0.6;
};

struct ReportConfig {
    std::string title = "Calligraphy Studio — a robot learns the nine basic strokes";
    bool inkOnPaper = true;
};

struct RunConfig {
    std::string description;
    std::vector<StrokeClass> classes;  ///< in the paper's order; never empty
    std::uint64_t seed = 1;
    /// "embedded" or an absolute path (a relative one is resolved when the file is read).
    std::string dataset = "embedded";
    EvaluatorConfig evaluator;
    ClassifierConfig classifier;
    VerificationConfig verification;
    LearningConfig learning;
    GalleryConfig gallery;
    RenderConfig render;
    ReportConfig report;

    RunConfig();  ///< all nine classes, the defaults above
};

/// Parses and validates a configuration. `source` names it in errors ("config quick.json");
/// relative paths in it are resolved against `baseFolder`.
RunConfig parseRunConfig(const std::string& text, const std::string& source,
                         const std::filesystem::path& baseFolder);

/// Reads FILE; InputError naming it when it is missing or bad.
RunConfig loadRunConfig(const std::filesystem::path& file);

/// The presets shipped in resources/config/ (compiled in): "quick" and "paper".
/// InputError listing them for another name.
RunConfig presetRunConfig(std::string_view name);
std::vector<std::string> presetNames();
/// The preset file's text, as shipped.
std::string presetRunConfigText(std::string_view name);

/// Every key with its value, canonical (keys in the order above): DIR/config.json, and what
/// --resume compares.
std::string runConfigJson(const RunConfig& config);

/// The first key (dotted) whose value differs between two configurations, or "" when equal.
std::string firstConfigDifference(const RunConfig& a, const RunConfig& b);

}  // namespace calligraphy
