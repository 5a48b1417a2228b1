// SPDX-License-Identifier: Apache-2.0
#include "practice/practice_quiz.h"

#include <algorithm>

namespace calligraphy::ui {

std::optional<double> studentPercentile(const grading::BrushworkGrade& brushwork) {
    return brushwork.brushPercentile ? brushwork.brushPercentile : brushwork.percentile;
}

void PracticeQuiz::start(int strokeCount, std::optional<int> only, int missesBeforeHint) {
    strokes_.clear();
    const auto ask = [this](int stroke) {
        StrokeResult result;
        result.stroke = stroke;
        strokes_.push_back(result);
    };
    if (only) {
        ask(*only);
    } else {
        for (int i = 0; i < strokeCount; ++i) {
            ask(i);
        }
    }
    current_ = 0;
    misses_ = 0;
    missesBeforeHint_ = std::max(1, missesBeforeHint);
    firstSeconds_.reset();
    lastSeconds_ = 0;
}

int PracticeQuiz::currentStroke() const {
    return finished() || !started() ? -1 : strokes_[static_cast<std::size_t>(current_)].stroke;
}

bool PracticeQuiz::currentHinted() const {
    return !finished() && started() && strokes_[static_cast<std::size_t>(current_)].hinted;
}

PracticeQuiz::Outcome PracticeQuiz::record(const grading::StrokeGrade& grade, double startSeconds,
                                           double endSeconds) {
    if (!started() || finished()) {
        return Outcome::Missed;
    }
    if (!firstSeconds_) {
        firstSeconds_ = startSeconds;
    }
    lastSeconds_ = std::max(lastSeconds_, endSeconds);
    StrokeResult& result = strokes_[static_cast<std::size_t>(current_)];
    ++result.attempts;
    result.grade = grade;
    if (grade.accepted) {
        result.accepted = true;
        ++current_;
        misses_ = 0;
        return Outcome::Accepted;
    }
    ++misses_;
    return misses_ == missesBeforeHint_ && !result.hinted ? Outcome::HintDue : Outcome::Missed;
}

void PracticeQuiz::markHinted() {
    if (started() && !finished()) {
        strokes_[static_cast<std::size_t>(current_)].hinted = true;
    }
}

void PracticeQuiz::skip() {
    if (started() && !finished()) {
        strokes_[static_cast<std::size_t>(current_)].skipped = true;
        ++current_;
        misses_ = 0;
    }
}

PracticeQuiz::Summary PracticeQuiz::summary() const {
    Summary summary;
    summary.strokes = static_cast<int>(strokes_.size());
    double scores = 0, percentiles = 0;
    int scored = 0, ranked = 0;
    for (const StrokeResult& result : strokes_) {
        summary.accepted += result.accepted;
        summary.attempts += result.attempts;
        if (result.grade && result.grade->brushwork.score) {
            scores += *result.grade->brushwork.score;
            ++scored;
        }
        const std::optional<double> percentile =
            result.grade ? studentPercentile(result.grade->brushwork) : std::nullopt;
        if (percentile) {
            percentiles += *percentile;
            ++ranked;
        }
    }
    if (scored) {
        summary.meanScore = scores / scored;
    }
    if (ranked) {
        summary.meanPercentile = percentiles / ranked;
    }
    summary.seconds = firstSeconds_ ? lastSeconds_ - *firstSeconds_ : 0;
    return summary;
}

}  // namespace calligraphy::ui
