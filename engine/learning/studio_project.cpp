// SPDX-License-Identifier: Apache-2.0
#include "learning/studio_project.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <system_error>

#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/json_reading.h"
#include "core/settings_table.h"
#include "evaluation/model_file.h"
#include "learning/learn_checkpoint.h"
#include "learning/learn_setting_fields.h"

namespace calligraphy {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr const char* kFormat = "calligraphy-studio-project";
constexpr int kVersion = 1;
constexpr const char* kDataset = "embedded";  // the only dataset a project can name (version 1)

std::string classId(StrokeClass stroke) {
    return std::string(strokeClassInfo(stroke).id);
}

// A section of project.json: each accessor names the key in its InputError.
class Section {
  public:
    Section(const json& object, std::string where) : object_(object), where_(std::move(where)) {
        if (!object_.is_object()) {
            throw InputError(where_ + ": must be an object");
        }
    }

    const std::string& where() const { return where_; }
    bool has(const char* key) const { return object_.contains(key); }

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

    // A whole number in [low, high]; an integral double (4.0, 1e2) counts as one.
    int integer(const char* key, int low, int high) const {
        const json& value = member(key);
        const std::string range = " in [" + std::to_string(low) + ", " + std::to_string(high) + "]";
        double number = 0;
        if (value.is_number_unsigned()) {
            const auto whole = value.get<std::uint64_t>();
            number = whole > static_cast<std::uint64_t>(high) ? static_cast<double>(high) + 1
                                                              : static_cast<double>(whole);
        } else if (value.is_number_integer()) {
            number = static_cast<double>(value.get<std::int64_t>());
        } else if (value.is_number_float()) {
            number = value.get<double>();
            if (!std::isfinite(number) || std::floor(number) != number) {
                throw InputError(where_ + ": \"" + key + "\" must be a whole number" + range);
            }
        } else {
            throw InputError(where_ + ": \"" + key + "\" must be a whole number" + range);
        }
        if (number < low || number > high) {
            throw InputError(where_ + ": \"" + key + "\" is " + value.dump() + ", not" + range);
        }
        return static_cast<int>(number);
    }

    // An Integer setting of core/settings_table.h, held to the table's range.
    int integer(const char* key, const Setting& setting) const {
        static_assert(sizeof(int) >= 4);
        return integer(key, static_cast<int>(setting.integerMinimum),
                       static_cast<int>(setting.integerMaximum));
    }

    double number(const char* key) const {
        const json& value = member(key);
        if (!value.is_number()) {
            throw InputError(where_ + ": \"" + key + "\" must be a number");
        }
        return value.get<double>();
    }

    // A seed in the table's range, written as decimal text (JSON numbers are doubles).
    std::uint64_t seed(const char* key) const {
        const std::string text = string(key);
        std::uint64_t value = 0;
        const char* end = text.data() + text.size();
        const auto [stop, error] = std::from_chars(text.data(), end, value);
        const auto low = static_cast<std::uint64_t>(settings::kSeed.integerMinimum);
        const auto high = static_cast<std::uint64_t>(settings::kSeed.integerMaximum);
        if (text.empty() || error != std::errc() || stop != end || value < low || value > high) {
            throw InputError(where_ + ": \"" + key + "\" must be a whole number from " +
                             std::to_string(low) + " to " + std::to_string(high) + " in a string");
        }
        return value;
    }

    // A name `parse` turns into a value (pointOrderFromName…), its InputError given the key.
    template <typename Parse>
    auto named(const char* key, Parse parse) const {
        const std::string name = string(key);
        try {
            return parse(name);
        } catch (const InputError& error) {
            throw InputError(where_ + ": \"" + key + "\": " + error.what());
        }
    }

  private:
    const json& object_;
    std::string where_;
};

StrokeClass classFrom(const Section& section) {
    const std::string id = section.string("class");
    const auto stroke = strokeClassFromId(id);
    if (!stroke) {
        throw InputError(section.where() + ": unknown stroke class \"" + id + "\"");
    }
    return *stroke;
}

// A plain relative path inside the project folder: a project never reaches outside itself.
std::string relativeFile(const Section& section) {
    const std::string file = section.string("file");
    const char* problem = nullptr;
    const fs::path path(file);
    if (file.empty()) {
        problem = "is empty";
    } else if (file.find('\0') != std::string::npos) {
        problem = "contains a NUL character";
    } else if (path.is_absolute() || path.has_root_path()) {
        problem = "is an absolute path";
    } else {
        for (const fs::path& part : path) {
            if (part == "..") {
                problem = "climbs out of the project folder (\"..\")";
            }
        }
    }
    if (problem != nullptr) {
        throw InputError(section.where() + ": \"file\" " + problem +
                         " (a project names its files relative to its folder)");
    }
    return file;
}

std::vector<StudioProjectEntry> entriesFrom(const json& project, const char* key,
                                            const std::string& where) {
    const json& list = Section(project, where).member(key);
    if (!list.is_array()) {
        throw InputError(where + ": \"" + key + "\" must be an array");
    }
    std::vector<StudioProjectEntry> entries;
    for (std::size_t i = 0; i < list.size(); ++i) {
        const Section entry(list[i], where + " \"" + key + "\" entry " + std::to_string(i + 1));
        entries.push_back({classFrom(entry), relativeFile(entry)});
    }
    return entries;
}

// True for a setting `learn` is from before: a version-1 project saved before the islands has
// neither them nor their interval (one population; an interval alone is ignored), one saved
// before the fitness has none (the paper's, see learnSettingsFrom).
bool savedBefore(const LearnSettingField& field, const Section& learn) {
    const auto lacks = [&](const Setting& setting) {
        return !learn.has(std::string(setting.name()).c_str());
    };
    if (field.setting == &settings::kIslands || field.setting == &settings::kMigrationInterval) {
        return lacks(settings::kIslands);
    }
    return field.setting == &settings::kFitness && lacks(settings::kFitness);
}

LearnSettings learnSettingsFrom(const Section& learn) {
    LearnSettings settings;
    settings.stroke = classFrom(learn);
    for (const LearnSettingField& field : learnSettingFields()) {
        const std::string key(field.setting->name());
        if (savedBefore(field, learn)) {
            continue;  // the LearnSettings default, or the fallback below
        }
        if (field.integer != nullptr) {
            settings.*field.integer = learn.integer(key.c_str(), *field.setting);
        } else if (field.seed != nullptr) {
            settings.*field.seed = learn.seed(key.c_str());
        } else if (field.number != nullptr) {
            settings.*field.number = learn.number(key.c_str());
        } else {
            learn.named(key.c_str(), [&](const std::string& name) {
                field.setChoice(settings, name);
                return 0;
            });
        }
    }
    // Projects saved before the fitness was stored were saved by a studio that learnt with the
    // paper's fitness alone.
    if (!learn.has(std::string(settings::kFitness.name()).c_str())) {
        settings.fitness = FitnessKind::Paper;
    }
    try {
        checkLearnSettings(settings);  // F ∈ (0, 2], Cr ∈ [0, 1]
    } catch (const InputError& error) {
        throw InputError(learn.where() + ": " + error.what());
    }
    return settings;
}

json entriesJson(const std::vector<StudioProjectEntry>& entries) {
    json list = json::array();
    for (const StudioProjectEntry& entry : entries) {
        list.push_back({{"class", classId(entry.stroke)}, {"file", entry.file}});
    }
    return list;
}

json learnJson(const LearnSettings& settings) {
    json learn = {{"class", classId(settings.stroke)}};
    for (const LearnSettingField& field : learnSettingFields()) {
        json& value = learn[std::string(field.setting->name())];
        if (field.integer != nullptr) {
            value = settings.*field.integer;
        } else if (field.seed != nullptr) {
            value = std::to_string(settings.*field.seed);  // JSON numbers are doubles
        } else if (field.number != nullptr) {
            value = settings.*field.number;
        } else {
            value = field.choiceName(settings);
        }
    }
    return learn;
}

}  // namespace

std::string studioProjectJson(const StudioProjectManifest& manifest) {
    const TrainingOptions& training = manifest.trainingOptions;
    const json document = {
        {"format", kFormat},
        {"version", kVersion},
        {"dataset", kDataset},
        {"learn", learnJson(manifest.learnSettings)},
        {"training",
         {{"maxEpochs", training.maxEpochs},
          {"patience", training.patience},
          {"seed", std::to_string(training.seed)}}},
        {"evaluators", entriesJson(manifest.evaluators)},
        {"runs", entriesJson(manifest.runs)},
    };
    if (!manifest.practiceFile.empty()) {
        json withPractice = document;
        withPractice["practice"] = {{"file", manifest.practiceFile}};
        return withPractice.dump(2) + "\n";
    }
    return document.dump(2) + "\n";
}

StudioProjectManifest parseStudioProjectJson(const std::string& text, const std::string& where) {
    const json document = parseOutsideJson(text, where);
    if (!hasStringKey(document, "format", kFormat)) {
        throw InputError(where + ": not a calligraphy studio project (\"format\" must be \"" +
                         kFormat + "\")");
    }
    const Section project(document, where);
    const json& version = project.member("version");
    if (!version.is_number_integer()) {
        throw InputError(where + ": \"version\" must be a whole number (this build reads 1)");
    }
    if (version.get<std::int64_t>() != kVersion) {
        throw InputError(where + ": project version " + version.dump() +
                         " is not the supported version 1");
    }
    if (project.string("dataset") != kDataset) {
        throw InputError(where +
                         ": \"dataset\" must be \"embedded\" (the only dataset a version-1 "
                         "project names)");
    }
    StudioProjectManifest manifest;
    manifest.learnSettings =
        learnSettingsFrom(Section(project.member("learn"), where + " \"learn\""));
    const Section training(project.member("training"), where + " \"training\"");
    manifest.trainingOptions.maxEpochs = training.integer("maxEpochs", settings::kEvaluatorEpochs);
    manifest.trainingOptions.patience = training.integer("patience", settings::kEvaluatorPatience);
    manifest.trainingOptions.seed = training.seed("seed");
    manifest.evaluators = entriesFrom(document, "evaluators", where);
    for (std::size_t i = 0; i < manifest.evaluators.size(); ++i) {
        for (std::size_t j = 0; j < i; ++j) {
            if (manifest.evaluators[j].stroke == manifest.evaluators[i].stroke) {
                throw InputError(where + ": \"evaluators\" names two evaluators of class \"" +
                                 classId(manifest.evaluators[i].stroke) + "\" (entries " +
                                 std::to_string(j + 1) + " and " + std::to_string(i + 1) + ")");
            }
        }
    }
    manifest.runs = entriesFrom(document, "runs", where);
    if (project.has("practice")) {  // absent from projects saved before practice was kept
        manifest.practiceFile =
            relativeFile(Section(project.member("practice"), where + " \"practice\""));
    }
    return manifest;
}

void writeStudioProject(const fs::path& folder, const StudioProject& project) {
    std::error_code error;
    for (const char* part : {"models", "runs"}) {
        fs::create_directories(folder / part, error);
        if (error) {
            throw InputError("project " + folder.string() + ": cannot create " +
                             (folder / part).string() + ": " + error.message());
        }
    }
    StudioProjectManifest manifest;
    manifest.learnSettings = project.learnSettings;
    manifest.trainingOptions = project.trainingOptions;
    for (const auto& [stroke, file] : project.evaluators) {
        const std::string relative = "models/" + classId(stroke) + ".cae";
        writeFileAtomically(folder / relative, *file);
        manifest.evaluators.push_back({stroke, relative});
    }
    for (std::size_t i = 0; i < project.runs.size(); ++i) {
        const LearnState& state = project.runs[i];
        char number[24];
        std::snprintf(number, sizeof number, "%02zu", i + 1);
        const std::string relative =
            std::string("runs/") + number + "-" + classId(state.settings.stroke) + ".checkpoint";
        writeFileAtomically(folder / relative, encodeCheckpoint(state));
        manifest.runs.push_back({state.settings.stroke, relative});
    }
    if (!project.practice.empty()) {
        manifest.practiceFile = "practice.json";
        writeFileAtomically(folder / manifest.practiceFile, practiceLogJson(project.practice));
    }
    writeFileAtomically(folder / "project.json", studioProjectJson(manifest));
}

StudioProject readStudioProject(const fs::path& folder) {
    const fs::path projectPath = folder / "project.json";
    const std::string where = projectPath.string();
    std::error_code error;
    if (fs::status(projectPath, error).type() == fs::file_type::not_found) {
        throw InputError(where + ": no such file (not a studio project folder)");
    }
    const StudioProjectManifest manifest =
        parseStudioProjectJson(readOutsideText(projectPath, where), where);
    StudioProject project;
    project.learnSettings = manifest.learnSettings;
    project.trainingOptions = manifest.trainingOptions;
    for (const StudioProjectEntry& entry : manifest.evaluators) {
        const fs::path file = folder / entry.file;
        auto model = std::make_shared<const std::vector<std::uint8_t>>(readFileBytes(file));
        const StrokeEvaluator evaluator = decodeEvaluator(*model, file.string());  // validates
        if (evaluator.strokeClass() != entry.stroke) {
            throw InputError(file.string() + ": holds the evaluator of class \"" +
                             classId(evaluator.strokeClass()) + "\", project.json says \"" +
                             classId(entry.stroke) + "\"");
        }
        project.evaluators[entry.stroke] = std::move(model);
    }
    for (const StudioProjectEntry& entry : manifest.runs) {
        const fs::path file = folder / entry.file;
        LearnState state = decodeCheckpoint(readFileBytes(file), file.string());
        if (state.settings.stroke != entry.stroke) {
            throw InputError(file.string() + ": holds a run of class \"" +
                             classId(state.settings.stroke) + "\", project.json says \"" +
                             classId(entry.stroke) + "\"");
        }
        project.runs.push_back(std::move(state));
    }
    if (!manifest.practiceFile.empty()) {
        const fs::path file = folder / manifest.practiceFile;
        project.practice =
            parsePracticeLogJson(readOutsideText(file, file.string()), file.string());
    }
    return project;
}

}  // namespace calligraphy
