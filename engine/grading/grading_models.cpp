// SPDX-License-Identifier: Apache-2.0
#include "grading/grading_models.h"

#include <algorithm>

#include "core/errors.h"
#include "evaluation/model_file.h"
#include "grading/pen_stroke.h"
#include "robot/kinematic_writer.h"
#include "strokes/training_sets.h"

namespace calligraphy::grading {

namespace fs = std::filesystem;

GradingModels::GradingModels(const StrokeDataset& dataset, std::vector<StrokeEvaluator> evaluators,
                             std::optional<StrokeTypeClassifier> classifier)
    : dataset_(&dataset), classifier_(std::move(classifier)) {
    for (StrokeEvaluator& evaluator : evaluators) {
        const StrokeClass type = evaluator.strokeClass();
        evaluators_.emplace(type, std::move(evaluator));
    }
}

GradingModels GradingModels::loadFolder(const StrokeDataset& dataset, const fs::path& folder) {
    if (!fs::is_directory(folder)) {
        throw InputError(folder.string() + ": not a folder of models");
    }
    std::vector<StrokeEvaluator> evaluators;
    for (const StrokeClassInfo& info : strokeTypeTable()) {
        const fs::path file = evaluatorPath(folder, info.stroke);
        if (fs::exists(file)) {
            evaluators.push_back(loadEvaluatorFor(file, info.stroke));
        }
    }
    std::optional<StrokeTypeClassifier> classifier;
    const fs::path classifierFile = strokeTypeClassifierPath(folder);
    if (fs::exists(classifierFile)) {
        classifier = loadStrokeTypeClassifier(classifierFile);
    }
    if (evaluators.empty() && !classifier) {
        throw InputError(folder.string() +
                         ": holds no evaluator (<class>.cae) and no stroke-type classifier "
                         "(stroke-types.cls); `--batch train-evaluator --out` and "
                         "`--batch train-classifier --out` make them");
    }
    return GradingModels(dataset, std::move(evaluators), std::move(classifier));
}

StrokeEvaluator* GradingModels::evaluator(StrokeClass type) {
    const auto found = evaluators_.find(type);
    return found == evaluators_.end() ? nullptr : &found->second;
}

std::vector<StrokeClass> GradingModels::evaluatedTypes() const {
    std::vector<StrokeClass> types;
    for (const auto& entry : evaluators_) {
        types.push_back(entry.first);
    }
    return types;
}

const std::vector<double>& GradingModels::referenceScores(StrokeClass type) {
    const auto known = references_.find(type);
    if (known != references_.end()) {
        return known->second;
    }
    std::vector<double>& scores = references_[type];
    StrokeEvaluator* scorer = evaluator(type);
    if (scorer && dataset_ && !dataset_->strokesOf(type, Split::Test).empty() &&
        isLearnable(*dataset_, type)) {
        const ClassSelection selection = selectClassSamples(*dataset_, type);
        scores = scorer->score(renderSamples(*dataset_, selection.test));
        std::sort(scores.begin(), scores.end());
    }
    return scores;
}

const std::vector<double>& GradingModels::brushReferenceScores(StrokeClass type) {
    const auto known = brushReferences_.find(type);
    if (known != brushReferences_.end()) {
        return known->second;
    }
    std::vector<double>& scores = brushReferences_[type];
    StrokeEvaluator* scorer = evaluator(type);
    if (!scorer || !dataset_ || dataset_->strokesOf(type, Split::Test).empty() ||
        !isLearnable(*dataset_, type)) {
        return scores;
    }
    const WritingSetup setup = defaultWritingSetup();
    const KinematicWriter writer(setup);
    std::vector<GrayImage> images;
    for (const SampleSpec& sample : selectClassSamples(*dataset_, type).test) {
        const StrokeRecord& stroke = dataset_->stroke(sample.source);
        const PenStroke pen = medianPenStroke(stroke.median);
        if (pen.empty()) {
            continue;
        }
        const WrittenStroke ink = writer.write(
            trajectoryOfPenStroke(pen, meanHalfWidth(stroke, BrushworkSettings{}.fallbackHalfWidth),
                                  setup),
            1);
        if (!ink.blank) {
            images.push_back(ink.scored);
        }
    }
    scores = scorer->score(images);
    std::sort(scores.begin(), scores.end());
    return scores;
}

double percentileAmong(const std::vector<double>& sorted, double value) {
    if (sorted.empty()) {
        return 0;
    }
    const auto below = std::lower_bound(sorted.begin(), sorted.end(), value);
    const auto above = std::upper_bound(sorted.begin(), sorted.end(), value);
    const double count =
        static_cast<double>(below - sorted.begin()) + 0.5 * static_cast<double>(above - below);
    return 100.0 * count / static_cast<double>(sorted.size());
}

}  // namespace calligraphy::grading
