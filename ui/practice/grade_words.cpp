// SPDX-License-Identifier: Apache-2.0
#include "practice/grade_words.h"

#include "dataset/display_names.h"
#include "evaluation/stroke_type_classifier.h"
#include "practice/practice_quiz.h"

namespace calligraphy::ui {

namespace {

// The quiz check's direction codes ("left", "up", "right-down"; grading/quiz_check.h) for
// where to start or end, said as a teacher would.
QString directionWords(const std::string& code) {
    const auto one = [](const std::string& part) -> QString {
        if (part == "left") {
            return GradeWords::tr("further to the left");
        }
        if (part == "right") {
            return GradeWords::tr("further to the right");
        }
        if (part == "up") {
            return GradeWords::tr("higher");
        }
        if (part == "down") {
            return GradeWords::tr("lower");
        }
        return QString();
    };
    const auto dash = code.find('-');
    if (dash == std::string::npos) {
        return one(code);
    }
    //: Where to start or end a stroke: %1 across ("further to the left"), %2 up or down.
    return GradeWords::tr("%1 and %2").arg(one(code.substr(0, dash)), one(code.substr(dash + 1)));
}

// The backwards hint's end: the end of the stroke to start at.
QString endWords(const std::string& code) {
    if (code == "left") {
        return GradeWords::tr("Written backwards: start at the left end.");
    }
    if (code == "right") {
        return GradeWords::tr("Written backwards: start at the right end.");
    }
    if (code == "top") {
        return GradeWords::tr("Written backwards: start at the top end.");
    }
    return GradeWords::tr("Written backwards: start at the bottom end.");
}

QString typeName(const std::optional<StrokeClass>& type) {
    return type ? strokeClassHanzi(*type) : GradeWords::tr("the stroke");
}

}  // namespace

QString GradeWords::strokeName(const CharacterRecord& character, int index) {
    const auto& type = character.strokes.at(static_cast<std::size_t>(index)).type;
    if (!type) {
        return tr("stroke %1").arg(index + 1);
    }
    //: A stroke of a character: %1 its number, %2 its type (横).
    return tr("stroke %1 (%2)").arg(index + 1).arg(strokeClassHanzi(*type));
}

QString GradeWords::labelName(const std::string& label) {
    if (label == kNotAStrokeLabel) {
        return tr("not a stroke");
    }
    if (const auto type = strokeClassFromId(label)) {
        return strokeClassHanzi(*type);
    }
    return QString::fromStdString(label);  // the classifier's other labels are names: 横折
}

QString GradeWords::hint(const grading::StrokeGrade& grade, const CharacterRecord& character) {
    const std::string& problem = grade.problem;
    const std::string& detail = grade.quiz.hintDetail;
    const int asked = grade.strokeIndex;
    if (problem == "none") {
        return tr("Good: the right stroke, written the right way.");
    }
    if (problem == "scribble") {
        return tr(
            "Scribbled: write the stroke in one smooth movement, without going back and "
            "forth.");
    }
    if (problem == "loop") {
        return tr("The stroke loops round: write it in one smooth movement, without a loop.");
    }
    if (problem == "wrong-order" && grade.quiz.matchesStroke >= 0) {
        //: %1 the later stroke written ("stroke 4 (横)"), %2 the one asked for.
        return tr("This is a later stroke, %1: write %2 first.")
            .arg(strokeName(character, grade.quiz.matchesStroke), strokeName(character, asked));
    }
    if (problem == "joined-strokes") {
        return tr("Two strokes joined: lift the brush at the end of %1.")
            .arg(strokeName(character, asked));
    }
    if (problem == "backwards") {
        return endWords(detail);
    }
    if (problem == "hook-missing") {
        return detail == "hook"
                   ? tr("The hook at the end is missing: flick the brush out at the end.")
                   : tr("The turn at the end is missing: turn the brush at the end.");
    }
    if (problem == "too-short") {
        return tr("Too short: carry the stroke on to its end.");
    }
    if (problem == "too-long") {
        return tr("Too long: stop where the stroke ends.");
    }
    if (problem == "start-off") {
        //: %1 where to move the start: "further to the left", "higher and further to the right".
        return tr("Start %1.").arg(directionWords(detail));
    }
    if (problem == "end-off") {
        return tr("End %1.").arg(directionWords(detail));
    }
    if (problem == "shape") {
        return tr("The shape differs from the stroke's: follow its line from start to end.");
    }
    if (problem == "reads-as-other") {
        //: %1 what the classifier reads the stroke as (横折), %2 the stroke asked for (横折钩).
        return tr("This reads as %1, not %2.")
            .arg(labelName(grade.brushwork.readingLabel), typeName(grade.targetType));
    }
    if (problem == "not-a-stroke") {
        return tr("This does not read as one stroke: write a single clear stroke.");
    }
    if (problem == "low-score") {
        return tr(
            "The brushwork scores below real strokes of its type: follow the stroke's line "
            "steadily, press into it evenly and lift the brush at its end.");
    }
    return QString::fromStdString(grade.hint);  // a problem newer than these words
}

QString GradeWords::headline(const grading::StrokeGrade& grade) {
    return grade.accepted ? tr("✓ Accepted") : tr("✗ Not yet");
}

QString GradeWords::reading(const grading::StrokeGrade& grade, const CharacterRecord& character) {
    QString reads;
    if (grade.problem == "wrong-order" && grade.quiz.matchesStroke >= 0) {
        reads = tr("reads as %1").arg(strokeName(character, grade.quiz.matchesStroke));
    } else if (grade.brushwork.reading && grade.brushwork.reading->accepted &&
               !grade.brushwork.readingLabel.empty()) {
        reads = tr("reads as %1").arg(labelName(grade.brushwork.readingLabel));
    } else if (grade.quiz.accepted) {
        reads = tr("reads as %1").arg(strokeName(character, grade.strokeIndex));
    } else {
        reads = tr("does not read as %1").arg(strokeName(character, grade.strokeIndex));
    }
    const QString way = grade.problem == "backwards" ? tr("backwards") : tr("the right way");
    //: The verdict's reading: %1 "reads as 横", %2 "the right way" or "backwards".
    return tr("%1 · %2").arg(reads, way);
}

QString GradeWords::figures(const PracticeGrade& result) {
    const grading::BrushworkGrade& brush = result.grade.brushwork;
    if (!brush.score) {
        return tr("no evaluator of this type: train one to score the brushwork");
    }
    const QString type = typeName(result.grade.targetType);
    QString text = tr("score %1").arg(*brush.score, 0, 'f', 2);
    if (const std::optional<double> percentile = studentPercentile(brush)) {
        //: %1 the percentile (0–100) of the score among real strokes of type %2 (their
        //: medians written with the robot's brush, as the student's stroke is).
        text += tr(" (better than %1 % of real %2 strokes)").arg(*percentile, 0, 'f', 0).arg(type);
    }
    if (result.robotScore) {  // its percentile: among the same strokes, as the student's
        text += tr(" · the robot %1").arg(*result.robotScore, 0, 'f', 2);
        if (result.robotPercentile) {
            text += tr(" (%1 %)").arg(*result.robotPercentile, 0, 'f', 0);
        }
    }
    return text;
}

}  // namespace calligraphy::ui
