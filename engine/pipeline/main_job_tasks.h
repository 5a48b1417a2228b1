// SPDX-License-Identifier: Apache-2.0
#pragma once

// The main job's independent tasks — the stroke-type classifier's training, each class's
// evaluator training, each class's learning, each class's render, the characters' refinement in
// runs of a few characters — run one at a time in a scratch folder of their own and carried
// back as files (the refinements as data). calligraphy-mpi hands them to its ranks; runMainJob
// with resume = true then finds them done and does the rest (verification, galleries, the
// characters' writing and measures, the report), so the files are those of the single-process
// run whatever the number of ranks.

#include <atomic>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/file_bundle.h"
#include "learning/differential_evolution.h"
#include "pipeline/main_job.h"
#include "pipeline/run_config.h"
#include "strokes/stroke_class.h"

namespace calligraphy {

enum class MainJobTaskKind { Classifier, Evaluator, Learning, Render, Refinement };

/// "classifier", "evaluator", "learning", "render", "refinement".
const char* mainJobTaskKindName(MainJobTaskKind kind);

struct MainJobTask {
    MainJobTaskKind kind = MainJobTaskKind::Classifier;
    StrokeClass stroke = StrokeClass::Heng;  ///< an evaluator's, a learning's, a render's
    /// A refinement's: characters [first, first + count) of its text (characterTextJob).
    CharacterText text = CharacterText::ShowcaseRefined;
    std::uint32_t first = 0, count = 0;
    /// A rough cost on one core, for scheduling the longest first and for the ETA.
    double expectedSeconds = 0;

    /// "evaluator heng", "learning na", "classifier", "render pie",
    /// "refinement benchmark 5-8".
    std::string name() const;
    /// Whether this task needs `other` done first (a class's learning needs its evaluator and
    /// the classifier, its render its learning, a refinement every learning).
    bool needs(const MainJobTask& other) const;
};

/// Where a run's tasks put their files: bundle paths "cache/…" are under the evaluator cache's
/// key folder, "run/…" under DIR/run, "renders/…" under DIR/renders.
struct MainJobTaskPlan {
    std::filesystem::path cacheFolder;    ///< ROOT/<key>
    std::filesystem::path runFolder;      ///< DIR/run
    std::filesystem::path rendersFolder;  ///< DIR/renders
    std::vector<MainJobTask> tasks;       ///< those not done yet, longest expected first
};

/// The tasks still to do for `options.out` (call after prepareMainJobFolder): an evaluator
/// not in the cache, a class not finished (with resume, a finished class folder is kept), the
/// classifier when not cached; each class's render when renders are on; when the characters
/// step will write (characters on, the nine classes among the configuration's), the showcase's
/// refinement and, with characters.refine, the benchmark set's, a few characters a task.
/// InputError for the configuration's errors (a bad dataset, a type too rare to learn), as
/// runMainJob would.
MainJobTaskPlan planMainJobTasks(const RunConfig& config, const MainJobOptions& options);

/// What the task needs from the run: a learning task the class's evaluator, the classifier and
/// the class folder as it stands (its checkpoint, to continue from); a render the class's
/// model; a refinement every model of DIR/run.
FileBundle mainJobTaskInputs(const MainJobTaskPlan& plan, const MainJobTask& task);

struct MainJobTaskHooks {
    const std::atomic<bool>* stop = nullptr;  ///< stop at the next epoch or generation
    /// After each learning generation.
    std::function<void(const DeLogLine&)> onGeneration;
    /// After each learning checkpoint: the class folder as it stands (bundle paths "run/…").
    std::function<void(const FileBundle&)> onCheckpoint;
};

struct MainJobTaskResult {
    bool finished = false;  ///< false: stopped (files then hold the checkpoint) or failed
    std::string failure;    ///< why it failed ("" when it did not)
    FileBundle files;       ///< what it made, bundle paths "cache/…", "run/…", "renders/…"
    double learningSeconds = 0;     ///< a learning task's, for DIR/timings.json
    std::string refinedCharacters;  ///< a refinement's (encodeRefinedCharacters)
};

/// Runs `task` of `config` in `scratch` (emptied first; the caller removes it after) with
/// `inputs` placed there, as runMainJob would run it. Never throws for the task's own errors:
/// they are the result's failure.
MainJobTaskResult runMainJobTask(const RunConfig& config, const MainJobTask& task,
                                 const std::filesystem::path& scratch, const FileBundle& inputs,
                                 const MainJobTaskHooks& hooks);

/// Places a task's files in the run (the class folder's quality.json, its "finished" mark,
/// last) and, for a learning task, adds its seconds to DIR/timings.json. A refinement's
/// characters are the caller's to keep (MainJobOptions::charactersRefinedElsewhere).
void placeMainJobTaskResult(const MainJobTaskPlan& plan, const MainJobOptions& options,
                            const MainJobTask& task, const MainJobTaskResult& result);
/// Places a checkpoint's files (onCheckpoint's bundle).
void placeMainJobTaskFiles(const MainJobTaskPlan& plan, const FileBundle& files);

/// A task as bytes and back (for the ranks' messages): InputError for anything else.
std::string encodeMainJobTask(const MainJobTask& task);
MainJobTask decodeMainJobTask(const std::string& bytes);

}  // namespace calligraphy
