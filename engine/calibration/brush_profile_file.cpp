// SPDX-License-Identifier: Apache-2.0
#include "calibration/brush_profile_file.h"

#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/json_reading.h"

namespace calligraphy {

std::string brushProfileJson(const BrushProfileRecord& record) {
    nlohmann::json measurements = nlohmann::json::array();
    for (const LineWidth& w : record.measurements) {
        measurements.push_back(
            {{"depth_mm", w.depth},
             {"width_mm", w.width},
             {"fitted_width_mm",
              2 * record.profile.radiusGain * std::pow(w.depth, record.profile.radiusExponent)}});
    }
    const nlohmann::json document = {
        {"format", "calligraphy-brush-profile"},
        {"version", 1},
        {"law", "width_mm = 2 * k * depth_mm ^ e"},
        {"k", record.profile.radiusGain},
        {"e", record.profile.radiusExponent},
        {"rms_error_mm", record.rmsError},
        {"measurements", measurements},
        {"source", record.source},
    };
    return document.dump(2) + "\n";
}

BrushProfile parseBrushProfileJson(const std::string& text, const std::string& where) {
    const nlohmann::json document = parseOutsideJson(text, where);
    if (!hasStringKey(document, "format", "calligraphy-brush-profile")) {
        throw InputError(
            where + ": not a brush profile (\"format\" must be \"calligraphy-brush-profile\")");
    }
    if (!document.contains("version") || !document["version"].is_number_integer() ||
        document["version"].get<int>() != 1) {
        throw InputError(where + ": unsupported brush profile version (this build reads 1)");
    }
    BrushProfile profile;
    for (const char* key : {"k", "e"}) {
        if (!document.contains(key) || !document[key].is_number()) {
            throw InputError(where + ": \"" + key + "\" must be a number");
        }
    }
    profile.radiusGain = document["k"].get<double>();
    profile.radiusExponent = document["e"].get<double>();
    try {
        brushFromProfile(profile);
    } catch (const InputError& error) {
        throw InputError(where + ": " + error.what());
    }
    return profile;
}

BrushModel readBrushProfileFile(const std::filesystem::path& path) {
    const std::string where = "brush profile " + path.string();
    return brushFromProfile(parseBrushProfileJson(readOutsideText(path, where), where));
}

}  // namespace calligraphy
