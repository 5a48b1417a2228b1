// SPDX-License-Identifier: Apache-2.0
#include "grading/stroke_grade.h"

#include <algorithm>

#include "core/errors.h"
#include "robot/kinematic_writer.h"

namespace calligraphy::grading {

std::string_view brushProblemId(BrushProblem problem) {
    switch (problem) {
        case BrushProblem::None:
            return "none";
        case BrushProblem::ReadsAsOther:
            return "reads-as-other";
        case BrushProblem::NotAStroke:
            return "not-a-stroke";
        case BrushProblem::LowScore:
            return "low-score";
    }
    return "none";
}

namespace {

// A label as people read it: a class's hanzi for one of the nine ids, else the label itself
// (the classifier's other labels are cnchar names already: "横折").
std::string labelWords(const std::string& label) {
    if (const auto type = strokeClassFromId(label)) {
        return std::string(strokeClassInfo(*type).hanzi);
    }
    return label;
}

void readImage(BrushworkGrade& grade, std::optional<StrokeClass> type, GradingModels* models,
               const GradeRules& rules) {
    if (!models) {
        return;
    }
    if (type) {
        if (StrokeEvaluator* evaluator = models->evaluator(*type)) {
            grade.score = evaluator->score({grade.image}).front();
            const std::vector<double>& references = models->referenceScores(*type);
            grade.referenceCount = references.size();
            if (!references.empty()) {
                grade.percentile = percentileAmong(references, *grade.score);
            }
            const std::vector<double>& brushed = models->brushReferenceScores(*type);
            if (!brushed.empty()) {
                grade.brushPercentile = percentileAmong(brushed, *grade.score);
                grade.lowScoreLimit = brushed.front() - rules.lowScoreMargin;
            }
        }
    }
    if (StrokeTypeClassifier* classifier = models->classifier()) {
        const std::vector<double> probabilities = classifier->probabilities({grade.image}).front();
        grade.reading = classifier->reading(probabilities);
        if (grade.reading->label >= 0) {
            grade.readingLabel =
                classifier->labels()[static_cast<std::size_t>(grade.reading->label)];
        }
        if (type) {
            const std::vector<int> labels = classifier->labelsOf(*type);
            grade.classifierKnowsTarget = !labels.empty();
            grade.readsAsTarget = StrokeTypeClassifier::readsAs(*grade.reading, labels);
            if (grade.classifierKnowsTarget) {
                grade.targetProbability =
                    StrokeTypeClassifier::probabilityOf(probabilities, labels);
            }
        }
    }
}

}  // namespace

BrushworkGrade gradeBrushwork(const PenStroke& written, const StrokeRecord& target,
                              GradingModels* models, const WritingSetup& setup,
                              const GradeRules& rules) {
    validatePenStroke(written, "the written stroke");
    const StrokeTrajectory trajectory = trajectoryOfPenStroke(
        written, meanHalfWidth(target, rules.brushwork.fallbackHalfWidth), setup, rules.brushwork);
    const KinematicWriter writer(setup);
    const WrittenStroke ink = writer.write(trajectory, 1);
    BrushworkGrade grade;
    grade.image = ink.scored;
    grade.inkWidthMm = ink.inkWidthMm;
    grade.inkHeightMm = ink.inkHeightMm;
    if (ink.blank) {
        throw InputError("the written stroke left no ink: every pressure is 0");
    }
    readImage(grade, target.type, models, rules);
    return grade;
}

BrushworkGrade gradeBrushworkImage(const GrayImage& image, StrokeClass type, GradingModels* models,
                                   const GradeRules& rules) {
    BrushworkGrade grade;
    grade.image = image;
    readImage(grade, type, models, rules);
    return grade;
}

BrushProblem brushworkVerdict(const BrushworkGrade& brushwork, const GradeRules& rules,
                              std::optional<StrokeClass> target, std::string& hint) {
    if (brushwork.reading && brushwork.reading->accepted) {
        if (brushwork.readingLabel == kNotAStrokeLabel) {
            hint = "this does not read as one stroke: write a single clear stroke";
            return BrushProblem::NotAStroke;
        }
        if (brushwork.classifierKnowsTarget && !brushwork.readsAsTarget &&
            brushwork.targetProbability.value_or(0) < rules.maxTargetProbability) {
            hint = "this reads as " + labelWords(brushwork.readingLabel) + ", not " +
                   (target ? std::string(strokeClassInfo(*target).hanzi) : std::string("it"));
            return BrushProblem::ReadsAsOther;
        }
    }
    const double limit = std::max(brushwork.lowScoreLimit.value_or(rules.minScore), rules.minScore);
    if (brushwork.score && *brushwork.score < limit) {
        hint =
            "the brushwork scores below real strokes of its type: follow the stroke's line "
            "steadily, press into it evenly and lift the brush at its end";
        return BrushProblem::LowScore;
    }
    return BrushProblem::None;
}

StrokeGrade gradeStroke(const PenStroke& written, const CharacterRecord& character, int strokeIndex,
                        GradingModels* models, const WritingSetup& setup, const GradeRules& rules) {
    validatePenStroke(written, "the written stroke");
    StrokeGrade grade;
    grade.strokeIndex = strokeIndex;
    grade.quiz = checkPathAgainstMedian(positionsOf(written), character, strokeIndex, rules.quiz);
    const StrokeRecord& target = character.strokes[static_cast<std::size_t>(strokeIndex)];
    grade.targetType = target.type;
    grade.seconds = strokeDuration(written);
    grade.brushwork = gradeBrushwork(written, target, models, setup, rules);
    if (!grade.quiz.accepted) {
        grade.problem = std::string(quizProblemId(grade.quiz.problem));
        grade.hint = grade.quiz.hint;
        return grade;
    }
    std::string hint;
    grade.brushProblem = brushworkVerdict(grade.brushwork, rules, target.type, hint);
    if (grade.brushProblem != BrushProblem::None) {
        grade.problem = std::string(brushProblemId(grade.brushProblem));
        grade.hint = hint;
        return grade;
    }
    grade.accepted = true;
    grade.problem = "none";
    grade.hint = grade.quiz.hint;
    return grade;
}

CharacterGrade gradeCharacter(const std::vector<PenStroke>& strokes,
                              const CharacterRecord& character, GradingModels* models,
                              const WritingSetup& setup, const GradeRules& rules) {
    if (strokes.size() != character.strokes.size()) {
        throw InputError(std::to_string(strokes.size()) + " strokes written; " + character.utf8() +
                         " has " + std::to_string(character.strokes.size()) +
                         " (strokes for another character?)");
    }
    for (std::size_t i = 0; i < strokes.size(); ++i) {
        validatePenStroke(strokes[i], "stroke " + std::to_string(i + 1));
    }
    CharacterGrade result;
    result.codepoint = character.codepoint;
    double scores = 0, percentiles = 0;
    int scored = 0, ranked = 0;
    for (std::size_t i = 0; i < strokes.size(); ++i) {
        StrokeGrade grade =
            gradeStroke(strokes[i], character, static_cast<int>(i), models, setup, rules);
        result.acceptedCount += grade.accepted;
        if (grade.brushwork.score) {
            scores += *grade.brushwork.score;
            ++scored;
        }
        if (grade.brushwork.percentile) {
            percentiles += *grade.brushwork.percentile;
            ++ranked;
        }
        result.strokes.push_back(std::move(grade));
    }
    if (scored) {
        result.meanScore = scores / scored;
    }
    if (ranked) {
        result.meanPercentile = percentiles / ranked;
    }
    if (strokes.front().front().time && strokes.back().back().time) {
        result.seconds = *strokes.back().back().time - *strokes.front().front().time;
    }
    result.accepted = result.acceptedCount == static_cast<int>(strokes.size());
    return result;
}

}  // namespace calligraphy::grading
