// SPDX-License-Identifier: Apache-2.0
#include "strokes/dataset_builder.h"

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/json_reading.h"
#include "core/random.h"
#include "strokes/dataset_file.h"
#include "strokes/dataset_limits.h"

namespace calligraphy {

namespace fs = std::filesystem;
using nlohmann::json;

Split splitOfCharacter(char32_t codepoint) {
    return mix64(codepoint) % 5 == 0 ? Split::Test : Split::Train;
}

namespace {

json parseJsonFile(const fs::path& path) {
    return readOutsideJson(path, path.string());
}

// "FILE (一, stroke 3)": where a reason points.
std::string strokeWhere(const fs::path& file, const std::string& character, std::size_t stroke) {
    return file.string() + " (" + character + ", stroke " + std::to_string(stroke + 1) + ")";
}

// Checked as a double, before it is narrowed to the float the dataset keeps.
bool coordinateInRange(const json& value) {
    return value.is_number() && std::abs(value.get<double>()) <= kMaxDatasetCoordinate;
}

Polyline parseMedian(const json& points, const fs::path& file) {
    Polyline median;
    if (!points.is_array()) {
        throw InputError(file.string() + ": a median is not a list of [x, y] points");
    }
    for (const json& point : points) {
        if (!point.is_array() || point.size() != 2 || !point[0].is_number() ||
            !point[1].is_number()) {
            throw InputError(file.string() + ": a median point is not [x, y]");
        }
        if (!coordinateInRange(point[0]) || !coordinateInRange(point[1])) {
            throw InputError(file.string() + ": a median point " + point.dump() +
                             " is out of range (±1e5 font units)");
        }
        median.push_back({point[0].get<float>(), point[1].get<float>()});
    }
    if (median.size() < 2) {
        throw InputError(file.string() + ": a median has fewer than two points");
    }
    return median;
}

// cnchar's names of one character: a list of strings (names are looked up as text).
std::vector<std::string> strokeNames(const json& names, const fs::path& file,
                                     const std::string& character) {
    std::vector<std::string> result;
    for (std::size_t i = 0; i < names.size(); ++i) {
        if (!names[i].is_string()) {
            std::string value = names[i].dump();
            if (value.size() > 40) {
                value = value.substr(0, 37) + "...";
            }
            throw InputError(file.string() + ": \"names\" of \"" + character + "\": stroke name " +
                             std::to_string(i + 1) + " is " + value + ", not a string");
        }
        result.push_back(names[i].get<std::string>());
    }
    return result;
}

// An outline's SVG path: a string, each of its points within the stored range.
OutlinePath strokeOutline(const json& path, const fs::path& file, const std::string& character,
                          std::size_t stroke) {
    if (!path.is_string()) {
        throw InputError(strokeWhere(file, character, stroke) +
                         ": \"strokes\" entry is not a string (an SVG path)");
    }
    OutlinePath outline;
    try {
        outline = parseSvgPath(path.get<std::string>());
    } catch (const InputError& problem) {
        throw InputError(strokeWhere(file, character, stroke) + ": " + problem.what());
    }
    return outline;
}

struct CharacterNames {
    char32_t codepoint;
    std::string utf8;
    std::vector<std::string> names;
};

StrokeDataset buildDatasetFrom(const fs::path& hanziWriterDataDir, const fs::path& strokeNamesJson);

}  // namespace

StrokeDataset buildDataset(const fs::path& hanziWriterDataDir, const fs::path& strokeNamesJson) {
    try {
        return buildDatasetFrom(hanziWriterDataDir, strokeNamesJson);
    } catch (const nlohmann::json::exception& error) {
        // A shape of the npm data the checks above do not name: still bad input, not a fault.
        throw InputError(hanziWriterDataDir.string() + " or " + strokeNamesJson.string() +
                         ": unexpected JSON (" + error.what() + ")");
    }
}

namespace {

StrokeDataset buildDatasetFrom(const fs::path& hanziWriterDataDir,
                               const fs::path& strokeNamesJson) {
    const json namesFile = parseJsonFile(strokeNamesJson);
    if (!namesFile.contains("names") || !namesFile["names"].is_object()) {
        throw InputError(strokeNamesJson.string() +
                         ": has no \"names\" object (make it with tools/stroke-names.js)");
    }

    std::vector<CharacterNames> entries;
    for (const auto& [utf8, names] : namesFile["names"].items()) {
        const auto codepoint = decodeSingleUtf8(utf8);
        if (!codepoint || !names.is_array()) {
            throw InputError(strokeNamesJson.string() + ": bad entry for \"" + utf8 + "\"");
        }
        CharacterNames entry{*codepoint, utf8, strokeNames(names, strokeNamesJson, utf8)};
        entries.push_back(std::move(entry));
    }
    std::sort(entries.begin(), entries.end(), [](const CharacterNames& a, const CharacterNames& b) {
        return a.codepoint < b.codepoint;
    });

    std::vector<CharacterRecord> characters;
    std::vector<const std::vector<std::string>*> keptNames;  // cnchar names of each kept character
    for (const CharacterNames& entry : entries) {
        const fs::path file = hanziWriterDataDir / (entry.utf8 + ".json");
        std::error_code error;
        if (!fs::exists(file, error)) {
            continue;  // cnchar knows characters that hanzi-writer-data does not draw
        }
        const json data = parseJsonFile(file);
        if (!data.contains("strokes") || !data.contains("medians") || !data["strokes"].is_array() ||
            !data["medians"].is_array() || data["strokes"].size() != data["medians"].size()) {
            throw InputError(file.string() + ": needs \"strokes\" and \"medians\" of equal length");
        }
        if (entry.names.size() != data["strokes"].size()) {
            continue;  // names and strokes pair up only when there are as many of each
        }
        if (entry.names.size() > kMaxCharacterStrokes) {
            throw InputError(file.string() + " (" + entry.utf8 + "): has " +
                             std::to_string(entry.names.size()) + " strokes, more than the " +
                             std::to_string(kMaxCharacterStrokes) + " a dataset holds");
        }
        CharacterRecord character;
        character.codepoint = entry.codepoint;
        character.split = splitOfCharacter(entry.codepoint);
        // Every usable character is kept, also one with no stroke of the nine classes (心, 出):
        // its strokes are types of their own (StrokeDataset types them), and it adds nothing
        // to the nine classes' pools, so their sets stay as they were.
        for (std::size_t s = 0; s < entry.names.size(); ++s) {
            StrokeRecord stroke;
            stroke.outline = strokeOutline(data["strokes"][s], file, entry.utf8, s);
            stroke.median = parseMedian(data["medians"][s], strokeWhere(file, entry.utf8, s));
            stroke.stroke = classifyStroke(entry.names[s], stroke.median);
            // What the dataset's reader would refuse, refused here with the npm file's names.
            if (const auto problem = strokeRecordProblem(stroke)) {
                throw InputError(
                    strokeWhere(file, entry.utf8, s) + ": its " + problem->field + " (\"" +
                    (problem->field == std::string("outline") ? "strokes" : "medians") +
                    "\" entry) " + problem->reason);
            }
            character.strokes.push_back(std::move(stroke));
        }
        characters.push_back(std::move(character));
        keptNames.push_back(&entry.names);
    }
    if (characters.empty()) {
        throw InputError(hanziWriterDataDir.string() +
                         ": no usable characters (is it the hanzi-writer-data package folder?)");
    }

    // Name indices refer to the sorted table of every name the kept characters use.
    std::vector<std::string> nameTable;
    for (const std::vector<std::string>* names : keptNames) {
        nameTable.insert(nameTable.end(), names->begin(), names->end());
    }
    std::sort(nameTable.begin(), nameTable.end());
    nameTable.erase(std::unique(nameTable.begin(), nameTable.end()), nameTable.end());
    if (nameTable.size() > kMaxDatasetStrokeNames) {
        throw InputError(strokeNamesJson.string() + ": the characters kept use " +
                         std::to_string(nameTable.size()) +
                         " different stroke names, more "
                         "than the " +
                         std::to_string(kMaxDatasetStrokeNames) +
                         " a dataset holds (cnchar has about 30)");
    }
    for (std::size_t c = 0; c < characters.size(); ++c) {
        for (std::size_t s = 0; s < characters[c].strokes.size(); ++s) {
            characters[c].strokes[s].nameIndex = static_cast<std::uint16_t>(
                std::lower_bound(nameTable.begin(), nameTable.end(), (*keptNames[c])[s]) -
                nameTable.begin());
        }
    }

    std::map<std::string, std::string> provenance;
    if (namesFile.contains("sources") && namesFile["sources"].is_object()) {
        for (const auto& [package, version] : namesFile["sources"].items()) {
            provenance["npm:" + package] = version.is_string() ? version.get<std::string>() : "";
        }
    }
    provenance["usable-characters"] = std::to_string(characters.size());
    provenance["split"] = "by character: test when splitmix64(code point) % 5 == 0";
    provenance["licence"] =
        "outlines and medians: Arphic Public License (via hanzi-writer-data / Make Me a Hanzi); "
        "stroke names: MIT (cnchar)";
    return StrokeDataset(std::move(provenance), std::move(nameTable), std::move(characters));
}

}  // namespace

}  // namespace calligraphy
