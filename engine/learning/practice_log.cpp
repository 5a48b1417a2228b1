// SPDX-License-Identifier: Apache-2.0
#include "learning/practice_log.h"

#include <cmath>
#include <locale>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "core/json_reading.h"

namespace calligraphy {

namespace {

using nlohmann::json;

constexpr const char* kFormat = "calligraphy-practice";
constexpr int kVersion = 1;

json optionalNumber(const std::optional<double>& value) {
    return value ? json(*value) : json(nullptr);
}

json attemptJson(const PracticeAttempt& attempt) {
    json points = json::array();
    for (const PracticePoint& p : attempt.points) {
        points.push_back({p.x, p.y, p.pressure, p.time});
    }
    return {{"character", attempt.character},
            {"stroke", attempt.stroke + 1},
            {"type", attempt.type},
            {"accepted", attempt.accepted},
            {"problem", attempt.problem},
            {"reads_as", attempt.readsAs},
            {"score", optionalNumber(attempt.score)},
            {"percentile", optionalNumber(attempt.percentile)},
            {"brush_percentile", optionalNumber(attempt.brushPercentile)},
            {"robot_score", optionalNumber(attempt.robotScore)},
            {"hinted", attempt.hinted},
            {"start_seconds", attempt.startSeconds},
            {"seconds", attempt.seconds},
            {"points", points}};
}

// One object of the file: each accessor names its place and key in its InputError.
class Fields {
  public:
    Fields(const json& object, std::string where) : object_(object), where_(std::move(where)) {
        if (!object_.is_object()) {
            throw InputError(where_ + ": must be an object");
        }
    }

    const json& member(const char* key) const {
        const auto found = object_.find(key);
        if (found == object_.end()) {
            throw InputError(where_ + ": missing \"" + key + "\"");
        }
        return *found;
    }
    std::string string(const char* key) const {
        const json& value = member(key);
        if (!value.is_string()) {
            throw InputError(where_ + ": \"" + key + "\" must be a string");
        }
        return value.get<std::string>();
    }
    bool boolean(const char* key) const {
        const json& value = member(key);
        if (!value.is_boolean()) {
            throw InputError(where_ + ": \"" + key + "\" must be true or false");
        }
        return value.get<bool>();
    }
    double number(const char* key) const {
        const json& value = member(key);
        if (!value.is_number() || !std::isfinite(value.get<double>())) {
            throw InputError(where_ + ": \"" + key + "\" must be a finite number");
        }
        return value.get<double>();
    }
    double time(const char* key) const {
        const double value = number(key);
        if (value < 0) {
            throw InputError(where_ + ": \"" + key + "\" must not be negative");
        }
        return value;
    }
    std::optional<double> optionalNumber(const char* key) const {
        if (member(key).is_null()) {
            return std::nullopt;
        }
        return number(key);
    }
    const json& array(const char* key, std::size_t most) const {
        const json& value = member(key);
        if (!value.is_array()) {
            throw InputError(where_ + ": \"" + key + "\" must be an array");
        }
        if (value.size() > most) {
            throw InputError(where_ + ": \"" + key + "\" holds " + std::to_string(value.size()) +
                             " entries; at most " + std::to_string(most) + " are read");
        }
        return value;
    }
    const std::string& where() const { return where_; }

  private:
    const json& object_;
    std::string where_;
};

PracticePoint pointFrom(const json& value, const std::string& where) {
    if (!value.is_array() || value.size() != 4) {
        throw InputError(where + ": a point is [x, y, pressure, time]");
    }
    double numbers[4];
    for (std::size_t i = 0; i < 4; ++i) {
        if (!value[i].is_number() || !std::isfinite(value[i].get<double>())) {
            throw InputError(where + ": a point's coordinates must be finite numbers");
        }
        numbers[i] = value[i].get<double>();
    }
    if (numbers[2] < 0 || numbers[2] > 1) {
        throw InputError(where + ": pressure " + std::to_string(numbers[2]) + " is outside [0, 1]");
    }
    if (numbers[3] < 0) {
        throw InputError(where + ": a point's time must not be negative");
    }
    return {numbers[0], numbers[1], numbers[2], numbers[3]};
}

PracticeAttempt attemptFrom(const Fields& fields) {
    PracticeAttempt attempt;
    attempt.character = fields.string("character");
    const json& stroke = fields.member("stroke");
    if (!stroke.is_number_integer() || stroke.get<std::int64_t>() < 1 ||
        stroke.get<std::int64_t>() > 1000) {
        throw InputError(fields.where() + ": \"stroke\" must be a whole number from 1 to 1000");
    }
    attempt.stroke = static_cast<int>(stroke.get<std::int64_t>()) - 1;
    attempt.type = fields.string("type");
    attempt.accepted = fields.boolean("accepted");
    attempt.problem = fields.string("problem");
    attempt.readsAs = fields.string("reads_as");
    attempt.score = fields.optionalNumber("score");
    attempt.percentile = fields.optionalNumber("percentile");
    attempt.brushPercentile = fields.optionalNumber("brush_percentile");
    attempt.robotScore = fields.optionalNumber("robot_score");
    attempt.hinted = fields.boolean("hinted");
    attempt.startSeconds = fields.time("start_seconds");
    attempt.seconds = fields.time("seconds");
    const json& points = fields.array("points", kMaxPracticePoints);
    for (std::size_t i = 0; i < points.size(); ++i) {
        attempt.points.push_back(
            pointFrom(points[i], fields.where() + " point " + std::to_string(i + 1)));
    }
    return attempt;
}

// A CSV cell: quoted when it holds a comma, a quote or a line break (RFC 4180).
std::string cell(const std::string& text) {
    if (text.find_first_of(",\"\r\n") == std::string::npos) {
        return text;
    }
    std::string quoted = "\"";
    for (const char c : text) {
        quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
    }
    return quoted + "\"";
}

std::string number(double value) {
    std::ostringstream out;
    out.imbue(std::locale::classic());  // a decimal point whatever the user's locale
    out.precision(6);
    out << value;
    return out.str();
}

std::string number(const std::optional<double>& value) {
    return value ? number(*value) : std::string();
}

}  // namespace

std::string practiceLogJson(const std::vector<PracticeSession>& sessions) {
    json list = json::array();
    for (const PracticeSession& session : sessions) {
        json attempts = json::array();
        for (const PracticeAttempt& attempt : session.attempts) {
            attempts.push_back(attemptJson(attempt));
        }
        list.push_back(
            {{"student", session.student}, {"date", session.date}, {"attempts", attempts}});
    }
    const json document = {{"format", kFormat}, {"version", kVersion}, {"sessions", list}};
    return document.dump(1) + "\n";
}

std::vector<PracticeSession> parsePracticeLogJson(const std::string& text,
                                                  const std::string& where) {
    const json document = parseOutsideJson(text, where);
    if (!hasStringKey(document, "format", kFormat)) {
        throw InputError(where + ": not a practice log (\"format\" must be \"" + kFormat + "\")");
    }
    const Fields top(document, where);
    const json& version = top.member("version");
    if (!version.is_number_integer() || version.get<std::int64_t>() != kVersion) {
        throw InputError(where + ": practice log version " + version.dump() +
                         " is not the supported version 1");
    }
    std::vector<PracticeSession> sessions;
    const json& list = top.array("sessions", kMaxPracticeSessions);
    for (std::size_t s = 0; s < list.size(); ++s) {
        const Fields fields(list[s], where + " session " + std::to_string(s + 1));
        PracticeSession session;
        session.student = fields.string("student");
        session.date = fields.string("date");
        const json& attempts = fields.array("attempts", kMaxPracticeAttempts);
        for (std::size_t a = 0; a < attempts.size(); ++a) {
            session.attempts.push_back(attemptFrom(
                Fields(attempts[a], fields.where() + " attempt " + std::to_string(a + 1))));
        }
        sessions.push_back(std::move(session));
    }
    return sessions;
}

std::string practiceCsv(const std::vector<PracticeSession>& sessions) {
    std::string csv =
        "student,date,attempt,character,stroke,type,accepted,problem,reads_as,score,percentile,"
        "brush_percentile,robot_score,hinted,start_seconds,seconds,points\r\n";
    for (const PracticeSession& session : sessions) {
        for (std::size_t i = 0; i < session.attempts.size(); ++i) {
            const PracticeAttempt& a = session.attempts[i];
            const std::vector<std::string> cells{cell(session.student),
                                                 cell(session.date),
                                                 std::to_string(i + 1),
                                                 cell(a.character),
                                                 std::to_string(a.stroke + 1),
                                                 cell(a.type),
                                                 a.accepted ? "true" : "false",
                                                 cell(a.problem),
                                                 cell(a.readsAs),
                                                 number(a.score),
                                                 number(a.percentile),
                                                 number(a.brushPercentile),
                                                 number(a.robotScore),
                                                 a.hinted ? "true" : "false",
                                                 number(a.startSeconds),
                                                 number(a.seconds),
                                                 std::to_string(a.points.size())};
            for (std::size_t c = 0; c < cells.size(); ++c) {
                csv += (c ? "," : "") + cells[c];
            }
            csv += "\r\n";
        }
    }
    return csv;
}

}  // namespace calligraphy
