// SPDX-License-Identifier: Apache-2.0
// `--batch run`: the main job (engine/pipeline/main_job.h), every step for the configured
// classes with a report, interruptible with Ctrl-C and resumable.
//
// Exit status: 0 finished, 2 bad input (a one-line reason naming the bad key or file),
// 1 internal failure or a finished job in which some classes failed (each listed on stderr and in
// the report), 130 interrupted by SIGINT or SIGTERM (128 + SIGINT, as shells report
// Ctrl-C): the run stopped at the next epoch or generation boundary, left a checkpoint, and
// `--resume` continues it.

#include <csignal>
#include <filesystem>
#include <iostream>
#include <optional>

#include "batch/batch_command.h"
#include "batch/batch_main.h"
#include "batch/command_line.h"
#include "batch/common_options.h"
#include "batch/run_command.h"
#include "batch/stop_on_signals.h"
#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/folder_lock.h"
#include "core/run_folder_layout.h"
#include "learning/learn_memory.h"
#include "pipeline/main_job.h"
#include "pipeline/run_config.h"
#include "pipeline/run_folder_guard.h"

namespace calligraphy::batch {

namespace fs = std::filesystem;

namespace {

constexpr int kExitInterrupted = 130;

}  // namespace

int runMainJobCommand(const std::vector<std::string>& arguments, const MainJobRunner& runner) {
    const std::vector<OptionSpec> specs{
        {"--config", "FILE", "the run configuration (JSON; keys in docs/configuration.md)"},
        {"--preset", "NAME",
         "a shipped configuration instead: quick (a few minutes) or paper (the paper's settings)"},
        {"--out", "DIR",
         "the run folder: DIR/report.html, DIR/summary.json, DIR/figures/, "
         "DIR/run/<class>/…"},
        {"--resume", "", "continue the interrupted run in DIR (same configuration)"},
        {"--cache", "DIR",
         "evaluator cache folder shared between runs (default: the config's "
         "evaluator.cache, else DIR/evaluators)"},
        {"--print-config", "", "print the effective configuration (every key) and exit"},
        {"--interrupt-after-generations", "N",
         "for tests: behave as if Ctrl-C were pressed after N learning generations of this "
         "session"},
    };
    const std::optional<ParsedOptions> parsed = parseCommandLine(
        arguments, specs,
        {"run", "[--config FILE | --preset quick|paper|characters] --out DIR [--resume]",
         "The main job: the dataset, an evaluator per class (trained, or reused from the "
         "cache when dataset and settings are unchanged), their verification against graded "
         "strokes (Fig. 6), learning each stroke (Algorithm 1), galleries, style variants, "
         "renders of the arm writing and a self-contained report DIR/report.html with "
         "DIR/summary.json and every figure in DIR/figures/. Without --config or --preset it "
         "runs the quick preset. Ctrl-C stops at the next generation with a checkpoint (exit "
         "status 130); --resume continues without redoing finished work. A class that fails "
         "(its learning throws, say) is reported in the report and summary.json and the job "
         "goes on with the others, exiting with status 1 at the end."});
    if (!parsed) {
        return kExitSuccess;
    }
    const ParsedOptions& options = *parsed;
    if (options.has("--config") && options.has("--preset")) {
        throw InputError("run: give --config FILE or --preset NAME, not both");
    }
    const RunConfig config = options.has("--config")
                                 ? loadRunConfig(options.required("--config"))
                                 : presetRunConfig(options.value("--preset", "quick"));
    if (options.has("--print-config")) {
        std::cout << runConfigJson(config);
        return kExitSuccess;
    }
    MainJobOptions job;
    job.out = options.required("--out");
    job.resume = options.has("--resume");
    // Every class learns with the same population, samples and points: one check covers all.
    checkLearnMemory(learnSettingsFor(config, StrokeClass::Heng));
    // Before anything is deleted: a file or a folder of the user's is refused (a folder is a run
    // folder only by the mark runs write), an evaluator cache where nothing can be written is
    // refused now, not after the first evaluator has trained, a second run into the same
    // folder is refused while the first holds it, and what killed runs left half-written goes.
    checkMainJobFolder(job.out);
    job.cache = options.value("--cache", "");
    const fs::path cache = evaluatorCacheRoot(config, job);
    checkWritableFolder(cache, "run: the evaluator cache");
    const FolderLock lock(job.out, "run folder");
    markRunFolder(job.out, kMainJobFolderKind);
    removeStaleTemporaries(job.out);
    job.progress = &std::cerr;
    job.stop = &stopRequestedBySignal();
    const long interruptAfter = options.integer("--interrupt-after-generations", 0, 1, 1000000000);
    if (interruptAfter > 0) {
        job.onGeneration = [interruptAfter](int generations) {
            if (generations == interruptAfter) {
                std::raise(SIGINT);  // through the real handler, as Ctrl-C would
            }
        };
    }
    const StopOnSignals handlers;
    const MainJobResult result = runner.run(config, job);
    if (result.outcome == MainJobOutcome::Interrupted) {
        std::cerr << "run: interrupted; continue with " << runner.command << " --resume --out "
                  << job.out.string()
                  << (options.has("--config") ? " --config " + options.required("--config")
                                              : " --preset " + options.value("--preset", "quick"))
                  << "\n";
        return kExitInterrupted;
    }
    if (!result.failures.empty()) {
        std::cerr << "run: finished with " << result.failures.size() << " failed class"
                  << (result.failures.size() == 1 ? "" : "es") << " (see "
                  << RunFolderLayout(job.out).report().string() << "):\n";
        for (const std::string& failure : result.failures) {
            std::cerr << "  " << failure << "\n";
        }
        std::cout << "run: finished with failures: " << RunFolderLayout(job.out).report().string()
                  << "\n";
        return kExitInternalFailure;
    }
    std::cout << "run: finished: " << RunFolderLayout(job.out).report().string() << "\n";
    return kExitSuccess;
}

std::vector<BatchCommand> pipelineCommands() {
    return {{"run", "the main job: every step for all nine classes, with a report (report.html)",
             [](const std::vector<std::string>& arguments) {
                 return runMainJobCommand(arguments, {"--batch run", runMainJob});
             }}};
}

}  // namespace calligraphy::batch
