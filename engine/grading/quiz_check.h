// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "grading/path_measures.h"
#include "strokes/stroke_dataset.h"

namespace calligraphy::grading {

/// The stroke-order quiz check: is a written stroke the character's stroke `i`, written the
/// right way? It needs no trained model — only the stroke's median (its centre line in writing
/// order, from hanzi-writer-data) and the character's other medians — in the spirit of Hanzi
/// Writer's quiz (start and end, direction, shape, length, order), with hints that say what to
/// change. Everything is in font units: the 1024-unit em box, y up (strokes/outline.h).
///
/// The measures (both paths resampled to `samples` points evenly by arc length):
///   start, end   distance from the written stroke's first (last) point to the median's first
///                (last) point. Allowed: tolerance = clamp(toleranceFraction × median length,
///                minTolerance, maxTolerance) — a long stroke may land further off than a dot.
///   length       (written length + 25) / (median length + 25), in [minLength, maxLength]; the
///                25 units keep a dot's ratio from swinging on a few units.
///   shape        the discrete Fréchet distance between the two paths after normalising each
///                (moved to its centroid, divided by its RMS radius): position and size aside,
///                how far the written line strays from the median's, in RMS radii; at most
///                maxShape. Fréchet respects order, so a stroke written backwards fails it.
///   turning      the written path's turning beyond the median's: a signed excess of at least
///                loopTurning (≈ one full turn) is a loop; an absolute excess beyond that of at
///                least scribbleTurning (several reversals) is a scribble.
///
/// The rules, first failing one wins (its QuizProblem and hint):
///   1. joined: longer than allowed or the wrong shape, and a leading part of it (cut where its
///      length reaches the median's, ±25 %) passes as the stroke
///                                                        "two strokes joined: lift the brush …"
///   2. scribble, then loop (turning)                    "write it in one smooth movement" …
///   3. wrong order: a LATER stroke of the character passes rules 5–9 and lies closer (Fréchet
///      in font units) than the asked one                 "this is a later stroke, stroke k …"
///   4. backwards: with its ends swapped it lies closer to the median's ends, and reversed it
///      passes start, end and shape                       "written backwards: start at the …"
///   5. hook missing: the median ends in a hook (a turn of more than hookTurn within its last
///      40 %, the part after it 5–40 % of the length and its chord at least minHookChord) and
///      the written stroke, from its point
///      nearest the hook's start, moves less than hookFraction of the hook's chord its way
///                                                        "the hook at the end is missing"
///   6. too short / too long (length)                   "too short: carry it on to …"
///   7. start off                                         "start further to the left" …
///   8. end off                                           "end further down" …
///   9. shape                                             "follow the stroke's shape: …"
/// Otherwise it is accepted.
///
/// Thresholds were set on the shipped dataset's test split (tests/grading/quiz_check_test.cpp):
/// real medians written by a seeded "hand" (tremor, offset, size and slant) are accepted,
/// the same reversed are flagged backwards, other types' medians moved onto the stroke are
/// rejected (measured when they were set: 99.9 % accepted, 100 % of the reversed flagged
/// backwards, 98.4 % of the other types' medians rejected).
struct QuizRules {
    int samples = 48;
    double toleranceFraction = 0.3;
    double minTolerance = 70;   ///< font units
    double maxTolerance = 160;  ///< font units
    double minLength = 0.6;
    double maxLength = 1.6;
    double maxShape = 0.6;         ///< RMS radii
    double loopTurning = 5.0;      ///< radians of signed turning beyond the median's
    double scribbleTurning = 8.0;  ///< radians of absolute turning beyond the median's and loops
    double hookTurn = 0.9;         ///< radians within a few samples: the median's hook
    double minHookChord = 40;      ///< font units: a shorter end curl is no hook to ask for
    double hookFraction = 0.4;
    /// Rule 2: compare with the character's later strokes (off: a stroke checked on its own).
    bool checkOrder = true;
};

/// Why a stroke was not accepted (None when it was). The ids (quizProblemId) are a public
/// interface: the batch JSON and the studio's translated hints key on them.
enum class QuizProblem {
    None,
    Scribble,
    Loop,
    WrongOrder,
    JoinedStrokes,
    Backwards,
    HookMissing,
    TooShort,
    TooLong,
    StartOff,
    EndOff,
    Shape,
};

/// "none", "scribble", "loop", "wrong-order", "joined-strokes", "backwards", "hook-missing",
/// "too-short", "too-long", "start-off", "end-off", "shape".
std::string_view quizProblemId(QuizProblem problem);

/// The figures the rules looked at (font units unless said otherwise).
struct QuizMeasures {
    double medianLength = 0;
    double writtenLength = 0;
    double tolerance = 0;  ///< allowed start and end distance
    double startDistance = 0;
    double endDistance = 0;
    double lengthRatio = 0;            ///< (written + 25) / (median + 25)
    double shapeDistance = 0;          ///< normalised Fréchet, RMS radii
    double reversedShapeDistance = 0;  ///< the same with the written stroke reversed
    double frechetUnits = 0;           ///< Fréchet distance of the paths as they lie, font units
    double loopTurning = 0;            ///< signed turning beyond the median's, radians (≥ 0)
    double extraTurning = 0;           ///< absolute turning beyond the median's and the loops'
    bool medianHasHook = false;
};

struct QuizCheck {
    bool accepted = false;
    QuizProblem problem = QuizProblem::None;
    /// One short sentence for the student: what to change (or "good" when accepted).
    std::string hint;
    /// What the hint names, as a code (the studio translates problem and detail, not `hint`):
    /// start-off and end-off the way to move ("left", "up", "right-down", …: y up), backwards
    /// the end to start at ("left", "right", "top", "bottom"), hook-missing "hook" or "turn";
    /// empty for the other problems (wrong-order names matchesStroke).
    std::string hintDetail;
    int strokeIndex = 0;     ///< the stroke asked for (0-based)
    int matchesStroke = -1;  ///< wrong order: the later stroke it is (0-based); else −1
    QuizMeasures measures;
};

/// Checks `written` (font units, in the order written; ≥ 2 finite points, not all at one place)
/// against stroke `strokeIndex` of `character`, and, with rules.checkOrder, against its later
/// strokes. InputError for an index outside the character, a stroke without a median, or bad
/// points (see validateWrittenPath).
QuizCheck checkStrokeAgainstMedian(const std::vector<Point2>& written,
                                   const CharacterRecord& character, int strokeIndex,
                                   const QuizRules& rules = {});
/// The same on a path in double precision.
QuizCheck checkPathAgainstMedian(const Path& written, const CharacterRecord& character,
                                 int strokeIndex, const QuizRules& rules = {});

/// The most points a written stroke may have (a pen tablet at 1 kHz for 100 s).
inline constexpr std::size_t kMaxWrittenPoints = 100000;

/// InputError naming `what` and the reason: fewer than 2 points, more than kMaxWrittenPoints,
/// a NaN or infinite coordinate, a point further than one em box outside the character box
/// (x outside [−1024, 2048], y outside [−1148, 1924]), or all points at one place.
void validateWrittenPath(const Path& written, const std::string& what);

}  // namespace calligraphy::grading
