// SPDX-License-Identifier: Apache-2.0
#include "grading/grade_json.h"

#include <iomanip>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "core/json_reading.h"

namespace calligraphy::grading {

namespace {

constexpr const char* kFormatName = "calligraphy-strokes";
constexpr int kFormatVersion = 1;

using Json = nlohmann::ordered_json;

PenStroke parseStroke(const nlohmann::json& stroke, const std::string& where) {
    if (!stroke.is_object() || !stroke.contains("points") || !stroke["points"].is_array()) {
        throw InputError(where +
                         ": must be an object with \"points\": [[x, y, pressure, time], "
                         "…]");
    }
    const auto& points = stroke["points"];
    if (points.size() > kMaxWrittenPoints) {
        throw InputError(where + ": " + std::to_string(points.size()) + " points; at most " +
                         std::to_string(kMaxWrittenPoints) + " are accepted");
    }
    PenStroke written;
    written.reserve(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
        const auto& point = points[i];
        bool numbers = point.is_array() && point.size() >= 2 && point.size() <= 4;
        for (std::size_t k = 0; numbers && k < point.size(); ++k) {
            numbers = point[k].is_number();
        }
        if (!numbers) {
            throw InputError(where + ": point " + std::to_string(i + 1) +
                             " is not [x, y], [x, y, pressure] or [x, y, pressure, time] of "
                             "numbers");
        }
        PenPoint p;
        p.x = point[0].get<double>();
        p.y = point[1].get<double>();
        if (point.size() >= 3) {
            p.pressure = point[2].get<double>();
        }
        if (point.size() == 4) {
            p.time = point[3].get<double>();
        }
        written.push_back(p);
    }
    return written;
}

WrittenCharacter parseCharacter(const nlohmann::json& entry, const std::string& where) {
    if (!entry.is_object()) {
        throw InputError(where + ": must be an object with \"strokes\"");
    }
    WrittenCharacter character;
    if (entry.contains("character")) {
        if (!entry["character"].is_string()) {
            throw InputError(where + ": \"character\" must be a string");
        }
        character.character = entry["character"].get<std::string>();
    }
    if (!entry.contains("strokes") || !entry["strokes"].is_array()) {
        throw InputError(where + ": \"strokes\" must be an array of {\"points\": …}");
    }
    const std::string named =
        character.character.empty() ? where : where + " (" + character.character + ")";
    for (std::size_t i = 0; i < entry["strokes"].size(); ++i) {
        character.strokes.push_back(
            parseStroke(entry["strokes"][i], named + ", stroke " + std::to_string(i + 1)));
    }
    return character;
}

template <typename T>
void putOptional(Json& object, const char* key, const std::optional<T>& value) {
    if (value) {
        object[key] = *value;
    }
}

Json brushworkObject(const BrushworkGrade& grade) {
    Json object = Json::object();
    putOptional(object, "score", grade.score);
    putOptional(object, "percentile", grade.percentile);
    putOptional(object, "brush_percentile", grade.brushPercentile);
    putOptional(object, "low_score_limit", grade.lowScoreLimit);
    if (grade.score) {
        object["reference_strokes"] = grade.referenceCount;
    }
    if (grade.reading) {
        object["reading"] = {{"label", grade.readingLabel},
                             {"probability", grade.reading->probability},
                             {"accepted", grade.reading->accepted},
                             {"reads_as_target", grade.readsAsTarget}};
        if (grade.targetProbability) {
            object["reading"]["target_probability"] = *grade.targetProbability;
        }
    }
    if (grade.inkWidthMm > 0 || grade.inkHeightMm > 0) {
        object["ink_mm"] = {grade.inkWidthMm, grade.inkHeightMm};
    }
    return object;
}

Json strokeObject(const StrokeGrade& grade) {
    Json object;
    object["stroke"] = grade.strokeIndex + 1;
    if (grade.targetType) {
        object["type"] = strokeClassId(*grade.targetType);
    }
    object["accepted"] = grade.accepted;
    object["problem"] = grade.problem;
    object["hint"] = grade.hint;
    const QuizMeasures& m = grade.quiz.measures;
    Json median = {{"accepted", grade.quiz.accepted},
                   {"problem", std::string(quizProblemId(grade.quiz.problem))},
                   {"start_distance", m.startDistance},
                   {"end_distance", m.endDistance},
                   {"tolerance", m.tolerance},
                   {"length_ratio", m.lengthRatio},
                   {"shape_distance", m.shapeDistance},
                   {"reversed_shape_distance", m.reversedShapeDistance},
                   {"frechet_units", m.frechetUnits}};
    if (grade.quiz.matchesStroke >= 0) {
        median["matches_stroke"] = grade.quiz.matchesStroke + 1;
    }
    object["median"] = median;
    object["brushwork"] = brushworkObject(grade.brushwork);
    putOptional(object, "seconds", grade.seconds);
    return object;
}

}  // namespace

std::vector<WrittenCharacter> parseWrittenStrokesJson(const std::string& text,
                                                      const std::string& where) {
    const nlohmann::json document = parseOutsideJson(text, where);
    if (!hasStringKey(document, "format", kFormatName)) {
        throw InputError(where + ": not a written-strokes file (\"format\" must be \"" +
                         kFormatName + "\")");
    }
    if (!document.contains("version") || !document["version"].is_number_integer() ||
        document["version"].get<int>() != kFormatVersion) {
        throw InputError(where +
                         ": unsupported written-strokes format version (this build "
                         "reads " +
                         std::to_string(kFormatVersion) + ")");
    }
    std::vector<WrittenCharacter> characters;
    if (document.contains("characters")) {
        if (!document["characters"].is_array()) {
            throw InputError(where + ": \"characters\" must be an array");
        }
        for (std::size_t i = 0; i < document["characters"].size(); ++i) {
            characters.push_back(parseCharacter(document["characters"][i],
                                                where + ", character " + std::to_string(i + 1)));
        }
    } else {
        characters.push_back(parseCharacter(document, where));
    }
    return characters;
}

std::vector<WrittenCharacter> readWrittenStrokesFile(const std::filesystem::path& path) {
    const std::string where = "strokes file " + path.string();
    return parseWrittenStrokesJson(readOutsideText(path, where), where);
}

std::string writtenStrokesToJson(const std::vector<WrittenCharacter>& characters) {
    // Written by hand rather than dumped: one point per line, numbers in their shortest form
    // (10 significant digits), so that the file reads and diffs as the strokes it holds.
    const auto number = [](double value) {
        std::ostringstream out;
        out << std::setprecision(10) << value;
        return out.str();
    };
    std::ostringstream out;
    out << "{\n  \"format\": \"" << kFormatName << "\",\n  \"version\": " << kFormatVersion
        << ",\n  \"characters\": [";
    for (std::size_t c = 0; c < characters.size(); ++c) {
        out << (c ? "," : "")
            << "\n    {\n      \"character\": " << Json(characters[c].character).dump()
            << ",\n      \"strokes\": [";
        const std::vector<PenStroke>& strokes = characters[c].strokes;
        for (std::size_t k = 0; k < strokes.size(); ++k) {
            out << (k ? "," : "") << "\n        {\"points\": [";
            for (std::size_t i = 0; i < strokes[k].size(); ++i) {
                const PenPoint& p = strokes[k][i];
                out << (i ? "," : "") << "\n          [" << number(p.x) << ", " << number(p.y)
                    << ", " << number(p.pressure);
                if (p.time) {
                    out << ", " << number(*p.time);
                }
                out << "]";
            }
            out << "\n        ]}";
        }
        out << "\n      ]\n    }";
    }
    out << "\n  ]\n}\n";
    return out.str();
}

std::string strokeGradeJson(const StrokeGrade& grade, int indent) {
    return strokeObject(grade).dump(indent);
}

std::string characterGradeJson(const CharacterGrade& grade, int indent) {
    Json object;
    object["character"] = encodeUtf8(grade.codepoint);
    object["accepted"] = grade.accepted;
    object["accepted_strokes"] = grade.acceptedCount;
    object["stroke_count"] = grade.strokes.size();
    putOptional(object, "mean_score", grade.meanScore);
    putOptional(object, "mean_percentile", grade.meanPercentile);
    putOptional(object, "seconds", grade.seconds);
    Json strokes = Json::array();
    for (const StrokeGrade& stroke : grade.strokes) {
        strokes.push_back(strokeObject(stroke));
    }
    object["strokes"] = strokes;
    return object.dump(indent);
}

std::string brushworkGradeJson(const BrushworkGrade& grade, StrokeClass type, bool accepted,
                               const std::string& problem, const std::string& hint, int indent) {
    Json object;
    object["type"] = strokeClassId(type);
    object["accepted"] = accepted;
    object["problem"] = problem;
    object["hint"] = hint;
    object["brushwork"] = brushworkObject(grade);
    return object.dump(indent);
}

}  // namespace calligraphy::grading
