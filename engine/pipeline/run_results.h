// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "characters/text_writing.h"
#include "core/gray_image.h"
#include "learning/differential_evolution.h"
#include "learning/learned_styles.h"
#include "learning/learning_run_folder.h"
#include "pipeline/evaluator_cache.h"
#include "pipeline/run_config.h"
#include "pipeline/style_variants.h"
#include "strokes/stroke_class.h"

namespace calligraphy {

/// What the main job found for one class: the figures of the report and summary.json.
struct ClassRunResult {
    StrokeClass stroke = StrokeClass::Heng;
    /// Why the class failed ("learning: …": the step and the error), empty when it did not.
    std::string failure;

    // The evaluator and its verification (Fig. 6), on strokes_per_grade strokes per grade.
    bool evaluatorFromCache = false;
    int evaluatorEpochs = 0;
    int evaluatorBestEpoch = 0;
    double evaluatorTrainingSeconds = 0;  ///< as recorded in the model (cached: when trained)
    std::array<std::vector<double>, 3> scoresByGrade;  ///< indexed by Grade (poor first)
    std::array<double, 3> medians{};
    double aucGoodVsPoor = 0;
    double spearman = 0;
    bool meetsTarget = false;

    // Learning (Algorithm 1) and its outputs.
    std::vector<DeLogLine> history;  ///< one line per generation
    int bestGeneration = 0;
    double bestFitness = 0;
    double learningSeconds = 0;  ///< summed over the sessions of a resumed run
    LearningQuality quality;
    StrokeTrajectory meanPath;       ///< the best model's means, in its writing order
    std::vector<GrayImage> gallery;  ///< as scored (white ink on black)
    std::vector<GrayImage> stages;   ///< the 15 stages (Fig. 7)
    /// The learnt styles (class fitness): the model, then the style variants the learner chose
    /// (RUN/<class>/styles.json); the report's Fig. 11 when there are at least two.
    std::vector<LearnedStyle> learnedStyles;
    /// Otherwise the gallery split by k-means on its images, as the paper's Fig. 11 does.
    std::vector<StyleVariant> styles;

    std::optional<std::filesystem::path> render;  ///< the arm-writing PNG, when rendered
};

/// The characters section: whole characters written with the run's learnt models.
struct CharactersRunResult {
    std::string note;                     ///< why there are none (or what went wrong), when set
    std::vector<std::uint32_t> showcase;  ///< the showcase text's characters (dataset indices)
    std::optional<TextJobResult> showcasePlaced, showcaseRefined, benchmark;
    bool benchmarkRefined = false;
    std::filesystem::path folder;  ///< DIR/characters
};

/// The whole run, as the report and summary.json present it.
struct RunResults {
    RunConfig config;
    std::string datasetProvenance;  ///< one line
    DatasetIdentity dataset;
    EvaluatorCacheKey cacheKey;
    std::filesystem::path cacheFolder;
    std::vector<ClassRunResult> classes;
    double totalSeconds = 0;       ///< this session's wall time
    std::string scoringPrecision;  ///< "bf16" or "fp32": how this session's evaluators scored
    std::string renderNote;        ///< why there are no renders, when there are none
    CharactersRunResult characters;
};

}  // namespace calligraphy
