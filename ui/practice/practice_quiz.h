// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <optional>
#include <vector>

#include "grading/stroke_grade.h"

namespace calligraphy::ui {

/// The percentile the studio shows and totals: the score's among the type's real strokes'
/// medians written with the same brush (what the verdict judges by: a brush stroke against brush
/// strokes), or, where the models have none, among the real strokes' font outlines.
std::optional<double> studentPercentile(const grading::BrushworkGrade& brushwork);

/// The character quiz's bookkeeping, apart from any widget: which stroke is asked for, how
/// often it was missed, when the robot is to show it, and the result at the end. A quiz asks
/// for a character's strokes in order (or for one stroke of it: a stroke type practised on its
/// own); a rejected stroke is asked for again, and after `missesBeforeHint` misses of it the
/// robot writes it as a hint (the student still writes it, or skips it).
class PracticeQuiz {
  public:
    /// What one asked stroke came to.
    struct StrokeResult {
        int stroke = 0;  ///< its index in the character
        int attempts = 0;
        bool accepted = false;
        bool skipped = false;
        bool hinted = false;                        ///< the robot showed it
        std::optional<grading::StrokeGrade> grade;  ///< the accepted attempt's, else the last
    };
    /// The result card's figures.
    struct Summary {
        int accepted = 0, strokes = 0, attempts = 0;
        std::optional<double> meanScore, meanPercentile;  ///< over the graded strokes with one
        double seconds = 0;                               ///< first pen down to the last pen up
    };
    enum class Outcome { Accepted, Missed, HintDue };

    /// Starts on a character of `strokeCount` strokes: every stroke in order, or only `only`.
    void start(int strokeCount, std::optional<int> only, int missesBeforeHint);
    bool started() const { return !strokes_.empty(); }
    bool finished() const { return started() && current_ >= static_cast<int>(strokes_.size()); }
    /// The stroke asked for now (an index into the character); −1 when finished.
    int currentStroke() const;
    /// 0-based place of the current stroke among the asked ones, and how many are asked.
    int position() const { return current_; }
    int askedCount() const { return static_cast<int>(strokes_.size()); }
    int misses() const { return misses_; }
    int missesBeforeHint() const { return missesBeforeHint_; }
    bool currentHinted() const;

    /// Takes the grade of an attempt at the current stroke, written from `startSeconds` to
    /// `endSeconds` (any one clock). Accepted: the next stroke is asked for. Missed: the same
    /// again; HintDue on the miss that reaches missesBeforeHint (once per stroke).
    Outcome record(const grading::StrokeGrade& grade, double startSeconds, double endSeconds);
    /// The robot has shown the current stroke.
    void markHinted();
    /// Gives the current stroke up (not accepted) and asks for the next.
    void skip();

    const std::vector<StrokeResult>& results() const { return strokes_; }
    Summary summary() const;

  private:
    std::vector<StrokeResult> strokes_;
    int current_ = 0;
    int misses_ = 0;
    int missesBeforeHint_ = 3;
    std::optional<double> firstSeconds_;
    double lastSeconds_ = 0;
};

}  // namespace calligraphy::ui
