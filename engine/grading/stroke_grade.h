// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/gray_image.h"
#include "grading/grading_models.h"
#include "grading/pen_stroke.h"
#include "grading/quiz_check.h"
#include "robot/writing_setup.h"
#include "strokes/stroke_dataset.h"

namespace calligraphy::grading {

/// How good the brushwork is, from the image the stroke leaves: the stroke written with the
/// robot's kinematic writer (the brush model the learner writes its samples with; see
/// BrushworkSettings for how a student's points and pressure become a trajectory), scored.
struct BrushworkGrade {
    GrayImage image;  ///< normalised 28×28, white ink on black, as the models see it
    double inkWidthMm = 0, inkHeightMm = 0;  ///< true size on the sheet (the writer's box)
    /// The type's Eq. 10 score (engine/evaluation/stroke_score.h) when the models have its
    /// evaluator, and its percentile among the type's real test strokes' scores.
    std::optional<double> score;
    std::optional<double> percentile;
    std::size_t referenceCount = 0;  ///< real test strokes the percentile is taken among
    /// The score's percentile among the same real strokes' medians written with the brush
    /// (GradingModels::brushReferenceScores): what the verdict judges by.
    std::optional<double> brushPercentile;
    /// Scores below this are poor brushwork (GradeRules::lowScoreMargin).
    std::optional<double> lowScoreLimit;
    /// The stroke-type classifier's reading, when the models have one.
    std::optional<StrokeTypeReading> reading;
    std::string readingLabel;                 ///< its label ("heng", "横折", "not-a-stroke")
    bool readsAsTarget = false;               ///< accepted, and one of the target type's labels
    bool classifierKnowsTarget = false;       ///< the classifier has a label for the target type
    std::optional<double> targetProbability;  ///< the classifier's probability of the target
};

/// The verdict rules beyond the quiz check's (quiz_check.h), in order after it:
///   reads as another stroke  the classifier accepts its reading, it is another type's label
///                            (only when it has one for the target) and the target's own
///                            probability is below maxTargetProbability — the median check has
///                            passed, so the classifier must be sure: "this reads as 横折, not
///                            横折钩"; not-a-stroke accepted: "this does not read as one
///                            stroke"
///   brushwork                the score lies below every one of the type's real test strokes'
///                            medians written with the same brush, by more than lowScoreMargin
///                            (BrushworkGrade::lowScoreLimit), or below minScore: "the
///                            brushwork scores below real strokes…". (A Tukey fence, Q1 −
///                            1.5·IQR, was tried: the scores' long lower tail put it above the
///                            lowest real strokes, and it turned away 16 % of real 横 medians.)
///                            The percentile among the font's outlines is reported beside it
///                            but not judged by: the brush's even width scores below the
///                            font's outlines whoever writes, so nearly every brush stroke
///                            would fall at its bottom.
struct GradeRules {
    QuizRules quiz;
    BrushworkSettings brushwork;
    double lowScoreMargin = 0;  ///< score units below the lowest brush-written real stroke
    double minScore = 0;        ///< and a floor of one's own (a teacher's setting)
    double maxTargetProbability = 0.05;
};

/// Additional problems of a full grade, after the quiz's; ids as quizProblemId's.
enum class BrushProblem { None, ReadsAsOther, NotAStroke, LowScore };
std::string_view brushProblemId(BrushProblem problem);  ///< "none", "reads-as-other", …

/// One written stroke graded against stroke `strokeIndex` of a character.
struct StrokeGrade {
    int strokeIndex = 0;
    std::optional<StrokeClass> targetType;
    QuizCheck quiz;
    BrushworkGrade brushwork;
    BrushProblem brushProblem = BrushProblem::None;
    bool accepted = false;
    std::string problem;            ///< the first failing rule's id ("none" when accepted)
    std::string hint;               ///< one short sentence: what to change
    std::optional<double> seconds;  ///< from the first point to the last
};

/// Writes `written` with the kinematic writer of `setup` and reads it with the models (any may
/// be missing: each figure is then absent). `target` gives the type and the width for the
/// pressure mapping. InputError for bad points (validatePenStroke).
BrushworkGrade gradeBrushwork(const PenStroke& written, const StrokeRecord& target,
                              GradingModels* models, const WritingSetup& setup,
                              const GradeRules& rules = {});
/// The same for an image already normalised (a scan or a robot's written stroke) of `type`.
BrushworkGrade gradeBrushworkImage(const GrayImage& image, StrokeClass type, GradingModels* models,
                                   const GradeRules& rules = {});

/// The whole grade: the quiz check (with the character's later strokes) and the brushwork.
/// `models` may be null: the quiz check alone decides. InputError as checkPathAgainstMedian
/// and validatePenStroke.
StrokeGrade gradeStroke(const PenStroke& written, const CharacterRecord& character, int strokeIndex,
                        GradingModels* models, const WritingSetup& setup = defaultWritingSetup(),
                        const GradeRules& rules = {});

/// The verdict of a brushwork grade alone (no median: `--batch grade --class`): its problem,
/// accepted when there is none.
BrushProblem brushworkVerdict(const BrushworkGrade& brushwork, const GradeRules& rules,
                              std::optional<StrokeClass> target, std::string& hint);

/// A whole character, stroke after stroke in order.
struct CharacterGrade {
    char32_t codepoint = 0;
    std::vector<StrokeGrade> strokes;
    int acceptedCount = 0;
    std::optional<double> meanScore;       ///< over the strokes with a score
    std::optional<double> meanPercentile;  ///< likewise
    std::optional<double> seconds;         ///< first point of the first stroke to the last's
    bool accepted = false;                 ///< every stroke accepted
};

/// InputError when the count of strokes is not the character's ("N strokes written, 永 has 5"),
/// or for a bad stroke (naming it).
CharacterGrade gradeCharacter(const std::vector<PenStroke>& strokes,
                              const CharacterRecord& character, GradingModels* models,
                              const WritingSetup& setup = defaultWritingSetup(),
                              const GradeRules& rules = {});

}  // namespace calligraphy::grading
