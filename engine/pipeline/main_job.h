// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <atomic>
#include <filesystem>
#include <functional>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "characters/refined_character.h"
#include "learning/differential_evolution.h"
#include "pipeline/run_config.h"

namespace calligraphy {

/// The texts the characters step writes, each into DIR/characters/<folder>.
enum class CharacterText { ShowcasePlaced, ShowcaseRefined, Benchmark };
inline constexpr CharacterText kCharacterTexts[] = {
    CharacterText::ShowcasePlaced, CharacterText::ShowcaseRefined, CharacterText::Benchmark};
/// "showcase-placed", "showcase-refined", "benchmark".
const char* characterTextFolder(CharacterText text);

/// How the main job is run (beyond its configuration).
struct MainJobOptions {
    std::filesystem::path out;    ///< DIR
    bool resume = false;          ///< continue DIR's run (its config.json must match)
    std::filesystem::path cache;  ///< evaluator cache root overriding the config's ("" = none)
    const std::atomic<bool>* stop = nullptr;  ///< set (e.g. by SIGINT): stop at the next boundary
    /// Called after each learning generation with the number run so far in this session (the
    /// command's test-only --interrupt-after-generations hooks in here).
    std::function<void(int generationsThisSession)> onGeneration;
    /// Called after each learning generation of a class, once its checkpoint (if this
    /// generation writes one) is on disk (calligraphy-mpi's ranks report and ship from here).
    std::function<void(StrokeClass, const DeLogLine&)> onLearningGeneration;
    std::ostream* progress = nullptr;  ///< progress lines (stderr); nullptr = silent
    /// The classes whose evaluator this run trained before runMainJob (calligraphy-mpi's
    /// ranks): found in the cache, they are still reported as trained, not cached.
    std::vector<StrokeClass> evaluatorsTrainedElsewhere;
    /// The classes whose render (DIR/renders/<id>.png) calligraphy-mpi's ranks made: the
    /// renders step keeps them.
    std::vector<StrokeClass> rendersMadeElsewhere;
    /// Per text, the characters calligraphy-mpi's ranks refined (refineTextCharacters): the
    /// characters step writes them without refining them again.
    std::map<CharacterText, RefinedCharacters> charactersRefinedElsewhere;
};

enum class MainJobOutcome { Finished, Interrupted };

/// How the job ended, and the classes that failed on the way ("na: learning: …"), in the
/// configuration's order. A failed class does not stop the job: the other classes go on, and
/// the report and summary.json list the failure.
struct MainJobResult {
    MainJobOutcome outcome = MainJobOutcome::Interrupted;
    std::vector<std::string> failures;
};

/// The main job (`--batch run`): for the configuration's classes, in order
///   1 dataset       the embedded dataset or config.dataset, checksummed for the cache key
///   2 evaluators    trained (TrainingOptions from config.evaluator, seed config.seed), or
///                   loaded from the cache when dataset and settings are unchanged
///   3 verification  scores of graded test strokes per grade, AUC, Spearman (Fig. 6)
///   4 learning      Algorithm 1 per class with checkpoints (Fig. 7, Fig. 8)
///   5 galleries     config.gallery.count samples of the best model (Fig. 10) and its styles
///                   by k-means (Fig. 11)
///   6 renders       the arm writing each class's best stroke (its mean trajectory) at
///                   render.moment, headless (OSMesa)
///   7 report        DIR/report.html, DIR/summary.json, DIR/figures/*.png
///
/// DIR layout:
///   config.json               the effective configuration (every key), checked by --resume
///   evaluators/<hash>/        the default evaluator cache (evaluator_cache.h)
///   verification/<class>.csv  grade,kind,score of every graded stroke
///   run/<class>/              exactly what `--batch learn --out DIR/run` writes
///                             (learning_run_folder.h), so `render --run DIR/run` works
///   renders/<class>.png       the arm writing the class's best stroke
///   timings.json              learning seconds per class, kept across sessions
///   figures/*.png             every figure of the report on its own
///   report.html, summary.json
///
/// Interrupting (options.stop) stops at the next epoch or generation boundary, leaving the
/// class's checkpoint, and returns Interrupted; with resume = true a later call skips the
/// evaluators already cached and the classes already learnt, continues the interrupted class
/// from its checkpoint (bit-identical to an uninterrupted run) and ends with the same results.
/// Without resume, DIR's previous outputs (but not the evaluator cache) are replaced.
/// A class that fails in a step (its evaluator's training, its verification, its learning or
/// its render throws) is recorded, skipped by the later steps, shown in the report and
/// summary.json ("failures") and returned in MainJobResult::failures; the job goes on with the
/// other classes. InputError for a bad dataset, a resume without a run in DIR or with another
/// configuration, an unreadable timings.json; any error training the stroke-type classifier
/// (no class could learn without it) ends the job.
MainJobResult runMainJob(const RunConfig& config, const MainJobOptions& options);

/// Where the evaluator cache lives: options.cache, else config.evaluator.cache, else
/// DIR/evaluators (RunFolderLayout::evaluators). The run command checks it before any work.
std::filesystem::path evaluatorCacheRoot(const RunConfig& config, const MainJobOptions& options);

/// What runMainJob does first: with options.resume, checks that options.out holds a run of this
/// configuration (InputError otherwise); without, removes an earlier run's outputs (never the
/// evaluator cache) and writes config.json. calligraphy-mpi's rank 0 calls it before handing
/// out the tasks, then runMainJob with resume = true.
void prepareMainJobFolder(const RunConfig& config, const MainJobOptions& options);

}  // namespace calligraphy
