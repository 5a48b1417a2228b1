// SPDX-License-Identifier: Apache-2.0
#pragma once

// The main job's steps (main_job.h) over one context. Each step reports its own progress; a
// class that fails in a step (its evaluator does not train, its learning throws…) is recorded in
// its ClassRunResult::failure and skipped by the later steps, and the job carries on with the
// other classes. A step returns false when a stop was requested (the job is then Interrupted).

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "characters/text_writing.h"
#include "evaluation/evaluator_training.h"
#include "evaluation/stroke_evaluator.h"
#include "evaluation/stroke_type_classifier.h"
#include "learning/stroke_type_training.h"
#include "pipeline/evaluator_cache.h"
#include "pipeline/main_job.h"
#include "pipeline/progress_reporter.h"
#include "pipeline/run_results.h"
#include "strokes/stroke_dataset.h"

namespace calligraphy {

inline constexpr int kMainJobSteps = 8;

/// What the steps share.
struct MainJobContext {
    MainJobContext(const RunConfig& c, const MainJobOptions& o, ProgressReporter& p)
        : config(c), options(o), progress(p) {}

    const RunConfig& config;
    const MainJobOptions& options;
    ProgressReporter& progress;
    RunResults results;

    // Step 1.
    StrokeDataset storage;  ///< config.dataset when it is a file
    const StrokeDataset* dataset = nullptr;
    // Step 2.
    TrainingOptions training;
    std::unique_ptr<EvaluatorCache> cache;
    /// Per class: the cached evaluator loaded in step 2 (to know it still loads), for step 3.
    std::vector<std::optional<StrokeEvaluator>> cached;
    std::vector<StrokeClass> trained;  ///< the classes whose evaluator step 2 trained
    std::optional<StrokeTypeClassifier> classifier;

    bool stopRequested() const { return options.stop != nullptr && options.stop->load(); }
    /// Records that `result`'s class failed in `step` and says so.
    void fail(ClassRunResult& result, const std::string& step, const std::string& reason);
};

/// "0.9055": `digits` decimals.
std::string fixedDigits(double value, int digits);

/// Step 2's start: the training options, the cache key and the cache (job.cache).
void openEvaluatorCache(MainJobContext& job);

/// The stroke-type classifier's training options of a configuration.
StrokeTypeTrainingOptions classifierTrainingOptions(const RunConfig& config);

/// Step 7's writing of `text`: its characters and settings, the models in DIR/run, and the
/// refinements job.options has of it.
TextJob characterTextJob(const MainJobContext& job, CharacterText text);

void loadDatasetStep(MainJobContext& job);       // 1
bool trainEvaluatorsStep(MainJobContext& job);   // 2
bool trainClassifierStep(MainJobContext& job);   // 2, the stroke-type classifier
void verifyEvaluatorsStep(MainJobContext& job);  // 3
bool learnClassesStep(MainJobContext& job);      // 4
void findStylesStep(MainJobContext& job);        // 5
void renderClassesStep(MainJobContext& job);     // 6
void writeCharactersStep(MainJobContext& job);   // 7
void writeReportStep(MainJobContext& job);       // 8

}  // namespace calligraphy
