// SPDX-License-Identifier: Apache-2.0
// Step 3 of the main job: each evaluator against graded test strokes (the paper's Fig. 6).

#include <algorithm>
#include <iomanip>
#include <sstream>

#include "core/atomic_file.h"
#include "core/run_folder_layout.h"
#include "core/statistics.h"
#include "evaluation/model_file.h"
#include "evaluation/verification.h"
#include "pipeline/main_job_steps.h"

namespace calligraphy {

namespace fs = std::filesystem;

namespace {

// The first strokes_per_grade strokes of each grade (makeGradedStrokes cycles through its kinds
// of distortion, so a prefix keeps the mix).
void verify(StrokeEvaluator& evaluator, const StrokeDataset& dataset, const RunConfig& config,
            ClassRunResult& result, const fs::path& csvPath) {
    const ClassVerification full = verifyEvaluator(evaluator, dataset, config.verification.seed);
    std::ostringstream csv;
    csv << "grade,kind,score\n" << std::fixed << std::setprecision(6);
    std::vector<double> scores, grades;
    for (std::size_t i = 0; i < full.strokes.size(); ++i) {
        const auto grade = static_cast<std::size_t>(full.strokes[i].grade);
        if (result.scoresByGrade[grade].size() >=
            static_cast<std::size_t>(config.verification.strokesPerGrade)) {
            continue;
        }
        result.scoresByGrade[grade].push_back(full.scores[i]);
        scores.push_back(full.scores[i]);
        grades.push_back(static_cast<double>(grade));
        csv << gradeName(full.strokes[i].grade) << "," << full.strokes[i].kind << ","
            << full.scores[i] << "\n";
    }
    for (std::size_t g = 0; g < 3; ++g) {
        result.medians[g] = median(result.scoresByGrade[g]);
    }
    result.aucGoodVsPoor = rocAuc(result.scoresByGrade[2], result.scoresByGrade[0]);
    result.spearman = spearmanRho(scores, grades);
    result.meetsTarget = result.medians[0] < result.medians[1] &&
                         result.medians[1] < result.medians[2] && result.aucGoodVsPoor >= 0.95;
    writeFileAtomically(csvPath, csv.str());
}

}  // namespace

void verifyEvaluatorsStep(MainJobContext& job) {
    const std::size_t classCount = job.results.classes.size();
    job.progress.beginStep(3, kMainJobSteps, "verification",
                           std::to_string(job.config.verification.strokesPerGrade) +
                               " graded strokes per grade and class",
                           static_cast<double>(classCount));
    for (std::size_t i = 0; i < classCount; ++i) {
        ClassRunResult& result = job.results.classes[i];
        if (!result.failure.empty()) {
            continue;
        }
        const std::string id = strokeClassId(result.stroke);
        try {
            StrokeEvaluator evaluator = job.cached[i]
                                            ? std::move(*job.cached[i])
                                            : loadEvaluator(job.cache->modelPath(result.stroke));
            job.cached[i].reset();
            const TrainingRecord& record = evaluator.training();
            result.evaluatorFromCache = std::find(job.trained.begin(), job.trained.end(),
                                                  result.stroke) == job.trained.end();
            result.evaluatorEpochs = record.epochsRun;
            result.evaluatorBestEpoch = record.bestEpoch;
            for (const EpochRecord& epoch : record.history) {
                result.evaluatorTrainingSeconds += epoch.seconds;
            }
            verify(evaluator, *job.dataset, job.config, result,
                   RunFolderLayout(job.options.out).verification() / (id + ".csv"));
        } catch (const std::exception& error) {
            job.fail(result, "verification", error.what());
            continue;
        }
        job.progress.update(static_cast<double>(i + 1),
                            id + ": AUC " + fixedDigits(result.aucGoodVsPoor, 3) + ", medians " +
                                fixedDigits(result.medians[0], 2) + " < " +
                                fixedDigits(result.medians[1], 2) + " < " +
                                fixedDigits(result.medians[2], 2),
                            true);
    }
}

}  // namespace calligraphy
