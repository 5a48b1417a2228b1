// SPDX-License-Identifier: Apache-2.0
#include "trajectory/trajectory_json.h"

#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "core/json_reading.h"

namespace calligraphy {

namespace {

constexpr const char* kFormatName = "calligraphy-trajectory";
constexpr int kFormatVersion = 1;

}  // namespace

StrokeTrajectory parseTrajectoryJson(const std::string& text, const std::string& where) {
    const nlohmann::json document = parseOutsideJson(text, where);
    if (!hasStringKey(document, "format", kFormatName)) {
        throw InputError(where + ": not a trajectory file (\"format\" must be \"" + kFormatName +
                         "\")");
    }
    if (!document.contains("version") || !document["version"].is_number_integer() ||
        document["version"].get<int>() != kFormatVersion) {
        throw InputError(where + ": unsupported trajectory format version (this build reads " +
                         std::to_string(kFormatVersion) + ")");
    }
    StrokeTrajectory trajectory;
    if (document.contains("order")) {
        if (!document["order"].is_string()) {
            throw InputError(where + ": \"order\" must be a string");
        }
        try {
            trajectory.order = pointOrderFromName(document["order"].get<std::string>());
        } catch (const InputError& error) {
            throw InputError(where + ": " + error.what());
        }
    }
    if (!document.contains("points") || !document["points"].is_array()) {
        throw InputError(where + ": \"points\" must be an array of [x, y, pressure]");
    }
    const auto& points = document["points"];
    for (std::size_t i = 0; i < points.size(); ++i) {
        const auto& point = points[i];
        const bool numbers = point.is_array() && point.size() == 3 && point[0].is_number() &&
                             point[1].is_number() && point[2].is_number();
        if (!numbers) {
            // JSON has no NaN: a null or a string here is how a NaN would arrive.
            throw InputError(where + ": point " + std::to_string(i + 1) +
                             " is not [x, y, pressure] of three numbers");
        }
        trajectory.points.push_back(
            {point[0].get<double>(), point[1].get<double>(), point[2].get<double>()});
    }
    try {
        validateTrajectory(trajectory);
    } catch (const InputError& error) {
        throw InputError(where + ": " + error.what());
    }
    return trajectory;
}

StrokeTrajectory readTrajectoryFile(const std::filesystem::path& path) {
    const std::string where = "trajectory file " + path.string();
    return parseTrajectoryJson(readOutsideText(path, where), where);
}

std::string trajectoryToJson(const StrokeTrajectory& trajectory, const std::string& className) {
    nlohmann::ordered_json document;
    document["format"] = kFormatName;
    document["version"] = kFormatVersion;
    if (!className.empty()) {
        document["class"] = className;
    }
    document["order"] = pointOrderName(trajectory.order);
    nlohmann::ordered_json points = nlohmann::ordered_json::array();
    for (const TrajectoryPoint& point : trajectory.points) {
        points.push_back({point.x, point.y, point.pressure});
    }
    document["points"] = points;
    return document.dump(2) + "\n";
}

}  // namespace calligraphy
