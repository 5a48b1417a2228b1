// SPDX-License-Identifier: Apache-2.0
#include "strokes/dataset_builder.h"

#include <algorithm>

#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/json_reading.h"
#include "core/random.h"
#include "strokes/dataset_file.h"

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

Polyline parseMedian(const json& points, const fs::path& file) {
    Polyline median;
    for (const json& point : points) {
        if (!point.is_array() || point.size() != 2 || !point[0].is_number() ||
            !point[1].is_number()) {
            throw InputError(file.string() + ": a median point is not [x, y]");
        }
        median.push_back({point[0].get<float>(), point[1].get<float>()});
    }
    if (median.size() < 2) {
        throw InputError(file.string() + ": a median has fewer than two points");
    }
    return median;
}

struct CharacterNames {
    char32_t codepoint;
    std::string utf8;
    std::vector<std::string> names;
};

}  // namespace

StrokeDataset buildDataset(const fs::path& hanziWriterDataDir, const fs::path& strokeNamesJson) {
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
        CharacterNames entry{*codepoint, utf8, names.get<std::vector<std::string>>()};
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
        CharacterRecord character;
        character.codepoint = entry.codepoint;
        character.split = splitOfCharacter(entry.codepoint);
        // Every usable character is kept, also one with no stroke of the nine classes (心, 出):
        // its strokes are types of their own (StrokeDataset types them), and it adds nothing
        // to the nine classes' pools, so their sets stay as they were.
        for (std::size_t s = 0; s < entry.names.size(); ++s) {
            StrokeRecord stroke;
            try {
                stroke.outline = parseSvgPath(data["strokes"][s].get<std::string>());
            } catch (const InputError& problem) {
                throw InputError(file.string() + ": stroke " + std::to_string(s) + ": " +
                                 problem.what());
            }
            stroke.median = parseMedian(data["medians"][s], file);
            stroke.stroke = classifyStroke(entry.names[s], stroke.median);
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

}  // namespace calligraphy
