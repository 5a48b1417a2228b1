// SPDX-License-Identifier: Apache-2.0
#include "pipeline/main_job.h"

#include <iomanip>
#include <sstream>

#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/run_folder_layout.h"
#include "nn/precision.h"
#include "pipeline/main_job_steps.h"

namespace calligraphy {

namespace fs = std::filesystem;

void prepareMainJobFolder(const RunConfig& config, const MainJobOptions& options) {
    const fs::path& out = options.out;
    const RunFolderLayout layout(out);
    const fs::path stored = layout.config();
    if (options.resume) {
        if (!fs::exists(stored)) {
            throw InputError("--resume: " + out.string() +
                             " holds no run to resume (no config.json); start it without --resume");
        }
        const RunConfig previous = loadRunConfig(stored);
        const std::string difference = firstConfigDifference(config, previous);
        if (!difference.empty()) {
            throw InputError("--resume: the configuration differs from the run in " + out.string() +
                             " at \"" + difference + "\" (" + stored.string() +
                             "); resume with that configuration or start a new run");
        }
        return;
    }
    // A fresh run replaces the outputs of an earlier one, never the evaluator cache, and only
    // the names this job writes.
    for (const fs::path& folder : layout.ownedFolders()) {
        fs::remove_all(folder);
    }
    for (const fs::path& file : layout.ownedFiles()) {
        fs::remove(file);
    }
    writeFileAtomically(stored, runConfigJson(config));
}

std::string fixedDigits(double value, int digits) {
    std::ostringstream text;
    text << std::fixed << std::setprecision(digits) << value;
    return text.str();
}

void MainJobContext::fail(ClassRunResult& result, const std::string& step,
                          const std::string& reason) {
    result.failure = step + ": " + reason;
    // What a failed class has half-made is not shown as a result.
    result.history.clear();
    result.stages.clear();
    result.gallery.clear();
    result.styles.clear();
    result.learnedStyles.clear();
    result.render.reset();
    result.meanPath.points.clear();
    progress.note(strokeClassId(result.stroke) + " failed in " + result.failure +
                  "; going on with the other classes");
}

MainJobResult runMainJob(const RunConfig& config, const MainJobOptions& options) {
    ProgressReporter progress(options.progress != nullptr ? *options.progress : discardedOutput());
    prepareMainJobFolder(config, options);

    MainJobContext job(config, options, progress);
    job.results.config = config;
    // A bad CALLIGRAPHY_PRECISION stops the run here, before any work, not at the first score.
    job.results.scoringPrecision = std::string(nn::precisionName(nn::scoringPrecision()));
    for (const StrokeClass stroke : config.classes) {
        job.results.classes.emplace_back();
        job.results.classes.back().stroke = stroke;
    }
    MainJobResult outcome;
    loadDatasetStep(job);
    if (!trainEvaluatorsStep(job) || !trainClassifierStep(job)) {
        return outcome;
    }
    verifyEvaluatorsStep(job);
    if (!learnClassesStep(job)) {
        return outcome;
    }
    findStylesStep(job);
    renderClassesStep(job);
    if (job.stopRequested()) {
        return outcome;
    }
    writeCharactersStep(job);
    if (job.stopRequested()) {
        return outcome;
    }
    writeReportStep(job);
    outcome.outcome = MainJobOutcome::Finished;
    for (const ClassRunResult& result : job.results.classes) {
        if (!result.failure.empty()) {
            outcome.failures.push_back(strokeClassId(result.stroke) + ": " + result.failure);
        }
    }
    return outcome;
}

}  // namespace calligraphy
