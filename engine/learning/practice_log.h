// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace calligraphy {

/// A student's practice as the studio keeps it in a project (PROJECT/practice.json) and
/// exports it (CSV): who practised when, and every stroke they wrote with its grade. Plain data:
/// the grade itself is engine/grading's (stroke_grade.h); this is what of it is kept.

/// One sampled point as written: font units (the 1024 em box, y up), pressure in [0, 1], and
/// seconds since the practice session began.
struct PracticePoint {
    double x = 0, y = 0;
    double pressure = 0.5;
    double time = 0;
};

/// One written stroke and its grade.
struct PracticeAttempt {
    std::string character;  ///< the character practised (UTF-8, one code point)
    int stroke = 0;         ///< the stroke asked for, 0-based
    std::string type;       ///< its stroke type's id ("heng", "hengzhe"; "" when unknown)
    bool accepted = false;
    std::string problem;  ///< the grade's problem id ("none", "backwards", "low-score", …)
    std::string readsAs;  ///< the classifier's reading label ("" without a classifier)
    std::optional<double> score;       ///< Eq. 10, when an evaluator of the type was there
    std::optional<double> percentile;  ///< among the type's real test strokes (font outlines)
    /// Among the same strokes' medians written with the robot's brush (the verdict's yardstick).
    std::optional<double> brushPercentile;
    std::optional<double> robotScore;  ///< the robot's own stroke of the type, beside it
    bool hinted = false;               ///< written after the robot showed the stroke
    double startSeconds = 0;           ///< pen down, seconds since the session began
    double seconds = 0;                ///< pen down to pen up
    std::vector<PracticePoint> points;
};

/// One sitting.
struct PracticeSession {
    std::string student;
    std::string date;  ///< ISO 8601, local time with its offset ("2026-12-22T09:30:00+08:00")
    std::vector<PracticeAttempt> attempts;
};

/// The most sessions, attempts per session and points per attempt a file may hold (a year of
/// daily practice; a pen tablet at 1 kHz for 100 s).
inline constexpr std::size_t kMaxPracticeSessions = 10000;
inline constexpr std::size_t kMaxPracticeAttempts = 100000;
inline constexpr std::size_t kMaxPracticePoints = 100000;

/// practice.json's text: {"format": "calligraphy-practice", "version": 1, "sessions": [{
/// "student", "date", "attempts": [{"character", "stroke" (1-based), "type", "accepted",
/// "problem", "reads_as", "score", "percentile", "brush_percentile", "robot_score" (null when
/// absent), "hinted",
/// "start_seconds", "seconds", "points": [[x, y, pressure, time]…]}]}]}.
std::string practiceLogJson(const std::vector<PracticeSession>& sessions);

/// Parses practice.json (core/json_reading.h's limits). InputError naming `where` and the
/// place for: not JSON, another format or version, a missing key or one of the wrong type, a
/// stroke number below 1, a non-finite or negative time, a pressure outside [0, 1], a point
/// that is not four numbers, or more than the limits above.
std::vector<PracticeSession> parsePracticeLogJson(const std::string& text,
                                                  const std::string& where);

/// Every attempt as one CSV row (RFC 4180, a header first): student, date, attempt (1-based
/// within its session), character, stroke (1-based), type, accepted, problem, reads_as, score,
/// percentile, brush_percentile, robot_score, hinted, start_seconds, seconds, points (the
/// count); absent
/// figures are empty cells.
std::string practiceCsv(const std::vector<PracticeSession>& sessions);

}  // namespace calligraphy
