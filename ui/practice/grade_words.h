// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <QCoreApplication>
#include <QString>

#include "session/session_results.h"
#include "strokes/stroke_dataset.h"

namespace calligraphy::ui {

/// A grade in the studio's words, translated. The engine's hints are English sentences for the
/// command line; the studio says them from the grade's problem id and its hint detail
/// (grading/quiz_check.h: QuizCheck::hintDetail, matchesStroke; the classifier's reading), so
/// every hint has a zh_CN translation.
class GradeWords {
    Q_DECLARE_TR_FUNCTIONS(GradeWords)

  public:
    /// "stroke 2 (横)", `index` from 0.
    static QString strokeName(const CharacterRecord& character, int index);
    /// A classifier label or type id as people read it: 横, 横折; "not a stroke".
    static QString labelName(const std::string& label);
    /// The one hint: what to change, or that it is good.
    static QString hint(const grading::StrokeGrade& grade, const CharacterRecord& character);
    /// "✓ Accepted" or "✗ Not yet".
    static QString headline(const grading::StrokeGrade& grade);
    /// Which stroke it reads as and which way it went: "reads as 横 · the right way".
    static QString reading(const grading::StrokeGrade& grade, const CharacterRecord& character);
    /// The brushwork figures beside the robot's: "score 0.83 (better than 41 % of real 横
    /// strokes) · the robot 0.86 (55 %)"; a note without an evaluator of the type.
    static QString figures(const PracticeGrade& grade);
};

}  // namespace calligraphy::ui
