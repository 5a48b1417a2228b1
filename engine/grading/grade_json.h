// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "grading/pen_stroke.h"
#include "grading/stroke_grade.h"

namespace calligraphy::grading {

/// The written-strokes file (JSON, UTF-8), read by `--batch grade-text --strokes FILE`:
///
///     {
///       "format": "calligraphy-strokes",
///       "version": 1,
///       "characters": [
///         { "character": "永",
///           "strokes": [
///             { "points": [[428, 824, 0.5, 0.00], [503, 781, 0.6, 0.05], …] },
///             …                                   // every stroke, in the order written
///           ] }
///       ]
///     }
///
/// Each point is [x, y], [x, y, pressure] or [x, y, pressure, time]: x, y in font units (the
/// 1024 em box, y up: x 0–1024, y −124–900, as hanzi-writer-data's medians), pressure in [0, 1]
/// (default 0.5), time in seconds (any origin; only differences count). One character may be
/// given without the "characters" list: {"format": …, "version": 1, "character": "永",
/// "strokes": […]}. "character" is optional; when given it must be the character graded.
/// Unknown keys are ignored, so files can carry notes. resources/examples/yong_strokes.json is
/// one.
struct WrittenCharacter {
    std::string character;  ///< UTF-8; empty when the file does not say
    std::vector<PenStroke> strokes;
};

/// InputError naming `where`, the character, the stroke and the point for anything malformed:
/// not this format, a point that is not 2–4 numbers (JSON has no NaN: a null or a string is how
/// one arrives), a stroke without points. The points themselves are validated when graded.
std::vector<WrittenCharacter> parseWrittenStrokesJson(const std::string& text,
                                                      const std::string& where);
std::vector<WrittenCharacter> readWrittenStrokesFile(const std::filesystem::path& path);

/// The same format for `characters` (what resources/examples/ holds).
std::string writtenStrokesToJson(const std::vector<WrittenCharacter>& characters);

/// The grades as JSON objects (text, `indent` as nlohmann's dump: −1 on one line). A stroke:
///   {"stroke": 1, "type": "dian", "accepted": true, "problem": "none", "hint": "…",
///    "median": {"accepted", "problem", "start_distance", "end_distance", "tolerance",
///               "length_ratio", "shape_distance", "reversed_shape_distance", "frechet_units",
///               "matches_stroke" (1-based, only for wrong-order)},
///    "brushwork": {"score", "percentile" (among the real test strokes' outlines),
///                  "brush_percentile" (among their medians written with the brush; the
///                  verdict's), "low_score_limit", "reference_strokes", "reading": {"label",
///                  "probability", "accepted", "reads_as_target"}, "ink_mm": [w, h]},
///    "seconds"}
/// — a figure the models could not give is left out. A character: {"character": "永",
/// "accepted", "accepted_strokes", "stroke_count", "mean_score", "mean_percentile", "seconds",
/// "strokes": [ … ]}.
std::string strokeGradeJson(const StrokeGrade& grade, int indent = -1);
std::string characterGradeJson(const CharacterGrade& grade, int indent = -1);
/// A brushwork grade alone (`--batch grade --class`): {"type", "accepted", "problem", "hint",
/// "brushwork": {…}}.
std::string brushworkGradeJson(const BrushworkGrade& grade, StrokeClass type, bool accepted,
                               const std::string& problem, const std::string& hint,
                               int indent = -1);

}  // namespace calligraphy::grading
