// SPDX-License-Identifier: Apache-2.0
#include "grading/quiz_check.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

#include "core/errors.h"
#include "strokes/stroke_class.h"

namespace calligraphy::grading {

namespace {

// Added to both lengths before their ratio: a dot's few units do not swing it.
constexpr double kLengthSlack = 25;

// Where `to` lies from `from`, as a code ("left", "up", "right-down"; y up); empty when they
// coincide. An axis is named when it carries at least 40 % of the offset, so a mostly
// horizontal miss is not called "up" for a few units. The studio translates the code
// (QuizCheck::hintDetail); directionWords says it in English.
std::string directionCode(const PathPoint& from, const PathPoint& to) {
    const double dx = to.x - from.x, dy = to.y - from.y;
    const double size = std::hypot(dx, dy);
    if (size <= 0) {
        return "";
    }
    std::string horizontal, vertical;
    if (std::abs(dx) >= 0.4 * size) {
        horizontal = dx < 0 ? "left" : "right";
    }
    if (std::abs(dy) >= 0.4 * size) {
        vertical = dy > 0 ? "up" : "down";  // y up
    }
    if (!horizontal.empty() && !vertical.empty()) {
        return horizontal + "-" + vertical;
    }
    return horizontal.empty() ? vertical : horizontal;
}

// The code in words: "further to the left", "higher", "further to the right and lower".
std::string directionWords(const std::string& code) {
    const auto dash = code.find('-');
    const auto words = [](const std::string& part) -> std::string {
        if (part == "left" || part == "right") {
            return "further to the " + part;
        }
        return part == "up" ? "higher" : part == "down" ? "lower" : "";
    };
    if (dash == std::string::npos) {
        return words(code);
    }
    return words(code.substr(0, dash)) + " and " + words(code.substr(dash + 1));
}

// Which end of the stroke `end` is, seen from its other end: "left", "top", …
std::string endWords(const PathPoint& end, const PathPoint& other) {
    const double dx = end.x - other.x, dy = end.y - other.y;
    if (std::abs(dx) >= std::abs(dy)) {
        return dx < 0 ? "left" : "right";
    }
    return dy > 0 ? "top" : "bottom";
}

// A median's hook: where it starts and its chord, when the median ends in a sharp turn.
struct Hook {
    PathPoint start;
    PathPoint end;
    double chord = 0;
};

std::optional<Hook> findHook(const Path& median, double length, const QuizRules& rules) {
    const int n = static_cast<int>(median.size());
    if (n < 8 || length <= 0) {
        return std::nullopt;
    }
    // Heading of each segment; a turn is the heading change over a window of three segments.
    std::vector<double> heading;
    for (int i = 1; i < n; ++i) {
        heading.push_back(std::atan2(median[static_cast<std::size_t>(i)].y - median[i - 1].y,
                                     median[static_cast<std::size_t>(i)].x - median[i - 1].x));
    }
    const int segments = static_cast<int>(heading.size());
    const int window = 3;
    for (int i = segments - 1 - 1; i >= static_cast<int>(0.6 * segments); --i) {
        const int j = std::min(segments - 1, i + window);
        const double turn =
            std::abs(std::remainder(heading[static_cast<std::size_t>(j)] -
                                        heading[static_cast<std::size_t>(std::max(0, i - 1))],
                                    2 * M_PI));
        if (turn < rules.hookTurn) {
            continue;
        }
        // The hook starts at the vertex where the single sharpest change of the window is.
        int corner = i;
        double sharpest = -1;
        for (int k = std::max(1, i - 1); k <= j; ++k) {
            const double change = std::abs(std::remainder(
                heading[static_cast<std::size_t>(k)] - heading[static_cast<std::size_t>(k - 1)],
                2 * M_PI));
            if (change > sharpest) {
                sharpest = change;
                corner = k;
            }
        }
        const double hookLength = length * (n - 1 - corner) / (n - 1);
        if (hookLength < 0.05 * length || hookLength > 0.4 * length) {
            return std::nullopt;
        }
        Hook hook;
        hook.start = median[static_cast<std::size_t>(corner)];
        hook.end = median.back();
        hook.chord = distance(hook.start, hook.end);
        return hook.chord >= rules.minHookChord && hook.chord > 0 ? std::optional<Hook>(hook)
                                                                  : std::nullopt;
    }
    return std::nullopt;
}

// Rules 5–9's measures of `written` (already resampled) against a median (resampled alike).
struct Comparison {
    QuizMeasures measures;
    std::optional<Hook> hook;
    bool startOk = false, endOk = false, lengthOk = false, shapeOk = false;
    bool hookMissing = false;
    bool passes() const { return startOk && endOk && lengthOk && shapeOk && !hookMissing; }
};

Comparison compare(const Path& written, double writtenLength, const Turning& writtenTurning,
                   const Path& median, double medianLength, const QuizRules& rules) {
    Comparison c;
    QuizMeasures& m = c.measures;
    m.medianLength = medianLength;
    m.writtenLength = writtenLength;
    m.tolerance =
        std::clamp(rules.toleranceFraction * medianLength, rules.minTolerance, rules.maxTolerance);
    m.startDistance = distance(written.front(), median.front());
    m.endDistance = distance(written.back(), median.back());
    m.lengthRatio = (writtenLength + kLengthSlack) / (medianLength + kLengthSlack);
    const Path medianShape = normalizedShape(median);
    m.shapeDistance = discreteFrechet(normalizedShape(written), medianShape);
    m.reversedShapeDistance = discreteFrechet(normalizedShape(reversed(written)), medianShape);
    m.frechetUnits = discreteFrechet(written, median);
    const Turning medianTurning = pathTurning(median);
    m.loopTurning =
        std::max(0.0, std::abs(writtenTurning.signedTotal) - std::abs(medianTurning.signedTotal));
    m.extraTurning =
        std::max(0.0, writtenTurning.absoluteTotal - medianTurning.absoluteTotal - m.loopTurning);
    c.startOk = m.startDistance <= m.tolerance;
    c.endOk = m.endDistance <= m.tolerance;
    c.lengthOk = m.lengthRatio >= rules.minLength && m.lengthRatio <= rules.maxLength;
    c.shapeOk = m.shapeDistance <= rules.maxShape;
    c.hook = findHook(median, medianLength, rules);
    m.medianHasHook = c.hook.has_value();
    if (c.hook) {
        // From the written point nearest the hook's start (in the second half), how far the
        // rest of the stroke goes the hook's way.
        const std::size_t half = written.size() / 2;
        std::size_t nearest = half;
        for (std::size_t i = half; i < written.size(); ++i) {
            if (distance(written[i], c.hook->start) < distance(written[nearest], c.hook->start)) {
                nearest = i;
            }
        }
        const double ux = (c.hook->end.x - c.hook->start.x) / c.hook->chord;
        const double uy = (c.hook->end.y - c.hook->start.y) / c.hook->chord;
        const double along = (written.back().x - written[nearest].x) * ux +
                             (written.back().y - written[nearest].y) * uy;
        c.hookMissing = along < rules.hookFraction * c.hook->chord;
    }
    return c;
}

struct Prepared {
    Path path;  ///< resampled
    double length = 0;
    Turning turning;
};

Prepared prepare(const Path& raw, const QuizRules& rules) {
    Prepared p;
    p.path = resampleEvenly(raw, rules.samples);
    p.length = pathLength(raw);
    p.turning = pathTurning(p.path);
    return p;
}

const Polyline& medianOf(const CharacterRecord& character, int index) {
    const Polyline& median = character.strokes[static_cast<std::size_t>(index)].median;
    if (median.empty()) {
        throw InputError("stroke " + std::to_string(index + 1) + " of " + character.utf8() +
                         " has no median to check against");
    }
    return median;
}

// The leading part of `raw` whose length is `length` (interpolated at the cut).
Path leadingPart(const Path& raw, double length) {
    Path part{raw.front()};
    double walked = 0;
    for (std::size_t i = 1; i < raw.size(); ++i) {
        const double step = distance(raw[i - 1], raw[i]);
        if (walked + step >= length) {
            const double t = step > 0 ? (length - walked) / step : 0;
            part.push_back({raw[i - 1].x + t * (raw[i].x - raw[i - 1].x),
                            raw[i - 1].y + t * (raw[i].y - raw[i - 1].y)});
            return part;
        }
        walked += step;
        part.push_back(raw[i]);
    }
    return part;
}

std::string strokeName(const CharacterRecord& character, int index) {
    const auto& type = character.strokes[static_cast<std::size_t>(index)].type;
    std::string name = "stroke " + std::to_string(index + 1);
    if (type) {
        name += " (" + std::string(strokeClassInfo(*type).hanzi) + ")";
    }
    return name;
}

// "hook" when the stroke's type is a hook (钩), else "turn": what the end is missing.
std::string hookCode(const CharacterRecord& character, int index) {
    const auto& type = character.strokes[static_cast<std::size_t>(index)].type;
    const bool hook =
        type && std::string_view(strokeClassInfo(*type).hanzi).find("钩") != std::string_view::npos;
    return hook ? "hook" : "turn";
}

std::string hookWords(const std::string& code) {
    return code == "hook" ? "the hook at the end is missing: flick the brush out at the end"
                          : "the turn at the end is missing: turn the brush at the end";
}

}  // namespace

std::string_view quizProblemId(QuizProblem problem) {
    switch (problem) {
        case QuizProblem::None:
            return "none";
        case QuizProblem::Scribble:
            return "scribble";
        case QuizProblem::Loop:
            return "loop";
        case QuizProblem::WrongOrder:
            return "wrong-order";
        case QuizProblem::JoinedStrokes:
            return "joined-strokes";
        case QuizProblem::Backwards:
            return "backwards";
        case QuizProblem::HookMissing:
            return "hook-missing";
        case QuizProblem::TooShort:
            return "too-short";
        case QuizProblem::TooLong:
            return "too-long";
        case QuizProblem::StartOff:
            return "start-off";
        case QuizProblem::EndOff:
            return "end-off";
        case QuizProblem::Shape:
            return "shape";
    }
    return "none";
}

void validateWrittenPath(const Path& written, const std::string& what) {
    if (written.size() < 2) {
        throw InputError(what + ": " + std::to_string(written.size()) +
                         " point(s); a stroke needs at least 2");
    }
    if (written.size() > kMaxWrittenPoints) {
        throw InputError(what + ": " + std::to_string(written.size()) + " points; at most " +
                         std::to_string(kMaxWrittenPoints) + " are accepted");
    }
    for (std::size_t i = 0; i < written.size(); ++i) {
        const PathPoint& p = written[i];
        if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
            throw InputError(what + ": point " + std::to_string(i + 1) +
                             " has a NaN or infinite coordinate");
        }
        if (p.x < -1024 || p.x > 2048 || p.y < -1148 || p.y > 1924) {
            std::ostringstream out;
            out << what << ": point " << i + 1 << " (" << p.x << ", " << p.y
                << ") lies far outside the character box (font units: x 0–1024, y −124–900)";
            throw InputError(out.str());
        }
    }
    if (pathLength(written) <= 0) {
        throw InputError(what + ": all points lie at one place; a stroke has to move");
    }
}

QuizCheck checkStrokeAgainstMedian(const std::vector<Point2>& written,
                                   const CharacterRecord& character, int strokeIndex,
                                   const QuizRules& rules) {
    return checkPathAgainstMedian(toPath(written), character, strokeIndex, rules);
}

QuizCheck checkPathAgainstMedian(const Path& written, const CharacterRecord& character,
                                 int strokeIndex, const QuizRules& rules) {
    const int strokeCount = static_cast<int>(character.strokes.size());
    if (strokeIndex < 0 || strokeIndex >= strokeCount) {
        throw InputError("stroke " + std::to_string(strokeIndex + 1) + " asked of " +
                         character.utf8() + ", which has " + std::to_string(strokeCount) +
                         " strokes");
    }
    validateWrittenPath(written, "the written stroke");
    const Prepared w = prepare(written, rules);
    const auto median = [&](int index) {
        return prepare(toPath(medianOf(character, index)), rules);
    };
    const Prepared target = median(strokeIndex);
    const Comparison c = compare(w.path, w.length, w.turning, target.path, target.length, rules);

    QuizCheck check;
    check.strokeIndex = strokeIndex;
    check.measures = c.measures;
    const QuizMeasures& m = c.measures;
    const auto reject = [&](QuizProblem problem, std::string hint, std::string detail = {}) {
        check.accepted = false;
        check.problem = problem;
        check.hint = std::move(hint);
        check.hintDetail = std::move(detail);
        return check;
    };

    // 1. This stroke and then more, without lifting the brush.
    if (m.lengthRatio > rules.maxLength || !c.shapeOk) {
        for (const double cut : {1.0, 0.85, 1.15, 0.75, 1.25}) {
            if (cut * target.length >= w.length) {
                continue;
            }
            const Prepared lead = prepare(leadingPart(written, cut * target.length), rules);
            const Comparison l =
                compare(lead.path, lead.length, lead.turning, target.path, target.length, rules);
            if (l.passes()) {
                return reject(QuizProblem::JoinedStrokes,
                              "two strokes joined: lift the brush at the end of " +
                                  strokeName(character, strokeIndex));
            }
        }
    }
    // 2. Not one stroke at all.
    if (m.extraTurning >= rules.scribbleTurning) {
        return reject(QuizProblem::Scribble,
                      "scribbled: write the stroke in one smooth movement, without going back "
                      "and forth");
    }
    if (m.loopTurning >= rules.loopTurning) {
        return reject(QuizProblem::Loop,
                      "the stroke loops round: write it in one smooth movement, without a loop");
    }
    // 3. A later stroke, and closer than the asked one.
    if (rules.checkOrder) {
        for (int later = strokeIndex + 1; later < strokeCount; ++later) {
            if (character.strokes[static_cast<std::size_t>(later)].median.empty()) {
                continue;
            }
            const Prepared other = median(later);
            const Comparison o =
                compare(w.path, w.length, w.turning, other.path, other.length, rules);
            if (o.passes() && o.measures.frechetUnits < m.frechetUnits) {
                check.matchesStroke = later;
                return reject(QuizProblem::WrongOrder,
                              "this is a later stroke, " + strokeName(character, later) +
                                  ": write " + strokeName(character, strokeIndex) + " first");
            }
        }
    }
    // 4. The right line, the wrong way.
    const double swappedStart = distance(w.path.front(), target.path.back());
    const double swappedEnd = distance(w.path.back(), target.path.front());
    if (swappedStart + swappedEnd < m.startDistance + m.endDistance &&
        m.reversedShapeDistance < m.shapeDistance && swappedStart <= m.tolerance &&
        swappedEnd <= m.tolerance && m.reversedShapeDistance <= rules.maxShape) {
        const std::string end = endWords(target.path.front(), target.path.back());
        return reject(QuizProblem::Backwards, "written backwards: start at the " + end + " end",
                      end);
    }
    // 5.–9.
    const std::string hook = hookCode(character, strokeIndex);
    if (c.hookMissing && c.startOk) {
        return reject(QuizProblem::HookMissing, hookWords(hook), hook);
    }
    if (m.lengthRatio < rules.minLength) {
        return reject(QuizProblem::TooShort, "too short: carry the stroke on to its end");
    }
    if (m.lengthRatio > rules.maxLength) {
        return reject(QuizProblem::TooLong, "too long: stop where the stroke ends");
    }
    if (!c.startOk) {
        const std::string where = directionCode(w.path.front(), target.path.front());
        return reject(QuizProblem::StartOff, "start " + directionWords(where), where);
    }
    if (!c.endOk) {
        const std::string where = directionCode(w.path.back(), target.path.back());
        return reject(QuizProblem::EndOff, "end " + directionWords(where), where);
    }
    if (!c.shapeOk) {
        return reject(QuizProblem::Shape,
                      "the shape differs from the stroke's: follow its line from start to end");
    }
    if (c.hookMissing) {
        return reject(QuizProblem::HookMissing, hookWords(hook), hook);
    }
    check.accepted = true;
    check.problem = QuizProblem::None;
    check.hint = "good: the right stroke, written the right way";
    return check;
}

}  // namespace calligraphy::grading
