// SPDX-License-Identifier: Apache-2.0
// The Practice panel's side of the session: a student's stroke graded on a worker by the
// engine's one grader (grading/stroke_grade.h), and the attempts kept for the project.

#include <QDateTime>
#include <exception>
#include <mutex>
#include <optional>

#include "core/errors.h"
#include "evaluation/model_file.h"
#include "grading/grading_models.h"
#include "learning/stroke_type_cache.h"
#include "robot/writing_setup.h"
#include "session/studio_session.h"
#include "session/worker_threads.h"

namespace calligraphy::ui {

/// The grader's models, made on a worker the first time a stroke is graded and kept: the real
/// strokes' reference scores they work out per type cost a second or so. GradingModels is not
/// thread-safe, so each grading job holds the mutex.
struct PracticeModels {
    std::map<StrokeClass, std::shared_ptr<const std::vector<std::uint8_t>>> files;
    std::mutex mutex;
    std::optional<grading::GradingModels> models;  ///< guarded by the mutex
    bool withClassifier = false;                   ///< guarded by the mutex
};

void StudioSession::gradePractice(const PracticeRequest& request) {
    const QString what = tr("Grading the stroke");
    if (request.character >= dataset_.characters().size()) {
        fail(what, tr("There is no character %1 in the dataset.").arg(request.character));
        return;
    }
    if (!practiceModels_) {
        practiceModels_ = std::make_shared<PracticeModels>();
        for (const auto& [stroke, entry] : evaluators_) {
            practiceModels_->files[stroke] = entry.file;
        }
    }
    bool classifierLoaded = false;
    {
        const std::lock_guard<std::mutex> lock(classifierMutex_);
        classifierLoaded = classifierFile_ != nullptr;
    }
    const auto models = practiceModels_;
    const std::filesystem::path classifierCache = classifierFolder();
    workers_->start([this, what, request, models, classifierLoaded, classifierCache] {
        try {
            const CharacterRecord& character = dataset_.characters()[request.character];
            const std::lock_guard<std::mutex> lock(models->mutex);
            // Made once; again when a classifier has been loaded since (a class-fitness run).
            if (!models->models || (classifierLoaded && !models->withClassifier)) {
                std::vector<StrokeEvaluator> evaluators;
                for (const auto& [stroke, file] : models->files) {
                    evaluators.push_back(decodeEvaluator(*file, strokeClassId(stroke) + ".cae"));
                }
                std::optional<StrokeTypeClassifier> classifier = loadedStrokeTypeClassifier();
                if (!classifier) {
                    classifier = findCachedStrokeTypeClassifier(classifierCache,
                                                                StrokeTypeTrainingOptions{});
                }
                models->withClassifier = classifier.has_value();
                models->models.emplace(dataset_, std::move(evaluators), std::move(classifier));
            }
            grading::GradeRules rules;
            rules.quiz.checkOrder = request.checkOrder;
            auto result = std::make_shared<PracticeGrade>();
            result->request = request;
            result->grade = grading::gradeStroke(request.written, character, request.stroke,
                                                 &*models->models, defaultWritingSetup(), rules);
            // The robot's own stroke beside it: the median written with the same brush.
            const StrokeRecord& target =
                character.strokes[static_cast<std::size_t>(request.stroke)];
            const grading::PenStroke robot = grading::medianPenStroke(target.median);
            if (!robot.empty()) {
                const grading::BrushworkGrade robotGrade = grading::gradeBrushwork(
                    robot, target, &*models->models, defaultWritingSetup(), rules);
                result->robotScore = robotGrade.score;
                result->robotPercentile =
                    robotGrade.brushPercentile ? robotGrade.brushPercentile : robotGrade.percentile;
            }
            post(this, [this, result] { emit practiceGraded(*result); });
        } catch (const std::exception& error) {
            post(this, [this, what, reason = QString::fromStdString(error.what())] {
                fail(what, reason);
            });
        }
    });
}

void StudioSession::setPracticeStudent(const QString& name) {
    if (name != practiceStudent_) {
        practiceStudent_ = name;
        practiceSittingOpen_ = false;
    }
}

QString StudioSession::practiceStudent() const {
    return practiceStudent_;
}

void StudioSession::recordPracticeAttempt(PracticeAttempt attempt) {
    if (!practiceSittingOpen_) {
        const QDateTime now = QDateTime::currentDateTime();
        practice_.push_back(
            {practiceStudent_.toStdString(),
             now.toOffsetFromUtc(now.offsetFromUtc()).toString(Qt::ISODate).toStdString(),
             {}});
        practiceSittingOpen_ = true;
    }
    practice_.back().attempts.push_back(std::move(attempt));
    emit practiceChanged();
}

double StudioSession::practiceSeconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - practiceClock_).count();
}

}  // namespace calligraphy::ui
