// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <string>
#include <vector>

#include "core/setting.h"

/// Every user-facing setting with a default and a limit, written once. The run
/// configuration (pipeline/run_config.cpp) reads its keys from these rows, the batch commands
/// their flags (app/batch), the studio its spin boxes' ranges and defaults (ui/), the engine's own
/// checks (checkLearnSettings) their limits, and docs/configuration.md's settings table is
/// generated from them (calligraphy_update_docs; docs_generated_test and settings_table_test check
/// it). tests/e2e/settings_bounds_test walks the table and checks that the configuration and the
/// command line accept and refuse the same values.
namespace calligraphy::settings {

inline constexpr std::int64_t kMaxSeed = std::int64_t{1} << 62;

inline constexpr Setting kSeed =
    onCommandLine(integerSetting("seed", "", 1, 0, kMaxSeed,
                                 "seed of evaluator training and learning: the same seed gives "
                                 "the same run"),
                  "learn train-evaluator train-classifier", "--seed", "S");

// The evaluators (the paper's Table 1 auto-encoder, trained by Adam).
inline constexpr Setting kEvaluatorEpochs = onCommandLine(
    integerSetting("evaluator.epochs", "", 40, 1, 100000, "at most this many epochs (early stop)"),
    "train-evaluator", "--epochs", "N");
inline constexpr Setting kEvaluatorBatch =
    onCommandLine(integerSetting("evaluator.batch", "", 64, 1, 4096, "images per Adam step"),
                  "train-evaluator", "--batch-size", "N");
inline constexpr Setting kEvaluatorPatience =
    onCommandLine(integerSetting("evaluator.patience", "", 6, 1, 100000,
                                 "epochs without a better validation loss before stopping"),
                  "train-evaluator", "--patience", "N");
inline constexpr Setting kEvaluatorLearningRate =
    numberSetting("evaluator.learning_rate", "", 0.001, 0, true, 1, "Adam's step size");
inline constexpr Setting kEvaluatorValidationFraction = numberSetting(
    "evaluator.validation_fraction", "", 0.1, 0, true, 0.5, "held out for early stopping");

// The stroke-type classifier the class fitness reads strokes with.
inline constexpr Setting kClassifierEpochs =
    onCommandLine(integerSetting("classifier.epochs", "", 8, 1, 1000, "training epochs"),
                  "train-classifier", "--epochs", "N");
inline constexpr Setting kClassifierPerType = onCommandLine(
    integerSetting("classifier.per_type", "", 240, 10, 5000, "real training strokes per type"),
    "train-classifier", "--per-type", "N");
inline constexpr Setting kClassifierFakes = onCommandLine(
    integerSetting("classifier.fakes", "", 2800, 60, 100000, "generated not-a-stroke images"),
    "train-classifier", "--fakes", "N");

// The verification against graded strokes (Fig. 6).
inline constexpr Setting kVerificationStrokesPerGrade =
    integerSetting("verification.strokes_per_grade", "", 100, 5, 100,
                   "graded strokes per grade (the paper's 100)");
inline constexpr Setting kVerificationSeed = integerSetting(
    "verification.seed", "", 20190610, 0, kMaxSeed, "seed of the graded strokes' distortions");

// Learning (Algorithm 1; the paper's §4.3 values are the defaults).
inline constexpr Setting kPoints =
    onCommandLine(integerSetting("learning.points", "T", 6, 2, 32, "trajectory points"), "learn",
                  "--points", "T");
inline constexpr Setting kPopulation =
    onCommandLine(integerSetting("learning.population", "Np", 60, 4, 100000, "population size"),
                  "learn", "--population", "NP");
inline constexpr Setting kGenerations =
    onCommandLine(integerSetting("learning.generations", "G", 2000, 1, 100000000, "generations"),
                  "learn", "--generations", "G");
inline constexpr Setting kSamples =
    onCommandLine(integerSetting("learning.samples", "l", 8, 1, 1000,
                                 "strokes sampled per model and generation (Eq. 14)"),
                  "learn", "--samples", "L");
inline constexpr Setting kF =
    onCommandLine(numberSetting("learning.F", "F", 0.9, 0, true, 2, "DE's scale factor (Eq. 7)"),
                  "learn", "--F", "F");
inline constexpr Setting kCr = onCommandLine(
    numberSetting("learning.Cr", "Cr", 0.6, 0, false, 1, "DE's crossover rate (Eq. 8)"), "learn",
    "--Cr", "CR");
inline constexpr Setting kWriter =
    onCommandLine(choiceSetting("learning.writer", "kinematic|simulated", "the robot that writes"),
                  "learn", "--writer", "KIND");
inline constexpr Setting kOrder = onCommandLine(
    choiceSetting("learning.order", "as-given|sorted-xy",
                  "point order: the points' own, or sorted by (x, y) as the paper does"),
    "learn", "--order", "ORDER");
inline constexpr Setting kFitness = onCommandLine(
    choiceSetting("learning.fitness", "class|paper",
                  "the class fitness (evaluator, stroke-type classifier, true size, motion, "
                  "variety) or the paper's Eq. 14"),
    "learn", "--fitness", "KIND");
inline constexpr Setting kIslands = onCommandLine(
    integerSetting("learning.islands", "", 1, 1, 64,
                   "DE populations of Np learning side by side, the best of each migrating to the "
                   "next along a ring (1: the paper's one population; I islands do I times the "
                   "work a generation)"),
    "learn", "--islands", "I");
inline constexpr Setting kMigrationInterval =
    onCommandLine(integerSetting("learning.migration_interval", "", 10, 1, 100000000,
                                 "generations between migrations along the ring of islands"),
                  "learn", "--migration-interval", "K");
inline constexpr Setting kCheckpointEvery =
    onCommandLine(integerSetting("learning.checkpoint_every", "", 50, 1, 100000000,
                                 "generations between checkpoints"),
                  "learn", "--checkpoint-every", "N");

// The main job's outputs.
inline constexpr Setting kGalleryCount =
    integerSetting("gallery.count", "", 25, 4, 400, "gallery samples per class (Fig. 10)");
inline constexpr Setting kGalleryStyles =
    integerSetting("gallery.styles", "", 2, 2, 5, "style variants per class (Fig. 11)");
inline constexpr Setting kRenderEnabled =
    booleanSetting("render.enabled", true, "render the arm writing");
inline constexpr Setting kRenderWidth =
    integerSetting("render.width", "", 960, 64, 4096, "render width in pixels");
inline constexpr Setting kRenderHeight =
    integerSetting("render.height", "", 540, 64, 4096, "render height in pixels");
inline constexpr Setting kRenderMoment = numberSetting(
    "render.moment", "", 0.6, 0, false, 1, "how far through the stroke the arm is shown");
// Whole characters (docs/characters.md), written once all nine classes have a learnt model.
inline constexpr Setting kCharactersEnabled = booleanSetting(
    "characters.enabled", true,
    "write whole characters from the learnt models: the showcase text placed and refined, and "
    "the 201-character benchmark set, measured against the font's glyphs");
inline constexpr Setting kCharactersRefine = booleanSetting(
    "characters.refine", false,
    "refine the benchmark set's strokes against the glyphs too (about 2½ minutes on two cores)");
inline constexpr Setting kReportInkOnPaper =
    booleanSetting("report.ink_on_paper", true,
                   "stroke images as black ink on white (false: white on black, as scored)");

// The studio's practice sheet (docs/studio.md#practice): the configuration carries it so that
// the whole table is one set of keys, but only the studio's character quiz reads it.
inline constexpr Setting kPracticeMissesBeforeHint =
    integerSetting("practice.misses_before_hint", "", 3, 1, 20,
                   "the studio's character quiz: misses of one stroke before the robot writes it "
                   "as a hint");

/// Every row above, in the configuration's key order.
const std::vector<const Setting*>& allSettings();

/// The rows of docs/configuration.md's settings table: "| `key` | range | default | help |".
std::string markdownRows();

}  // namespace calligraphy::settings
