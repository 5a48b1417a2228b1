// SPDX-License-Identifier: Apache-2.0
#include "learning/studio_project.h"

#include <cstdio>
#include <system_error>

#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/json_reading.h"
#include "core/json_section_reader.h"
#include "core/setting_field_json.h"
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

// project.json's own version key: 1 is the only one this build reads.
constexpr Setting kVersionRow = integerSetting("version", "", kVersion, kVersion, kVersion, "");

// The Evaluator panel's training settings, under the keys the studio has always written.
const std::vector<SettingField<TrainingOptions>>& trainingFields() {
    static const auto fields =
        SettingFields<TrainingOptions>()
            .integer(settings::kEvaluatorEpochs, &TrainingOptions::maxEpochs)
            .as("maxEpochs")
            .integer(settings::kEvaluatorPatience, &TrainingOptions::patience)
            .seed(settings::kSeed, &TrainingOptions::seed)
            .list();
    return fields;
}

StrokeClass classFrom(JsonSectionReader& section) {
    std::vector<std::string> ids;
    for (const StrokeClassInfo& info : strokeTypeTable()) {
        ids.emplace_back(info.id);
    }
    return *strokeClassFromId(section.choice("class", "", ids));
}

// A plain relative path inside the project folder: a project never reaches outside itself.
std::string relativeFile(JsonSectionReader& section) {
    const std::string file = section.string("file", "");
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
        throw InputError(section.where() + ": \"" + section.key("file") + "\" " + problem +
                         " (a project names its files relative to its folder)");
    }
    return file;
}

std::vector<StudioProjectEntry> entriesFrom(JsonSectionReader& project, const char* key) {
    std::vector<StudioProjectEntry> entries;
    for (JsonSectionReader& entry : project.objects(key)) {
        const StrokeClass stroke = classFrom(entry);
        entries.push_back({stroke, relativeFile(entry)});
        entry.rejectUnknownKeys();
    }
    return entries;
}

// True for a setting `learn` is from before: a version-1 project saved before the islands has
// neither them nor their interval (one population; an interval alone is ignored), one saved
// before the fitness has none (the paper's, see learnSettingsFrom).
bool savedBefore(const LearnSettingField& field, const JsonSectionReader& learn) {
    const auto lacks = [&](const Setting& setting) { return !learn.has(setting.name()); };
    if (field.setting == &settings::kIslands || field.setting == &settings::kMigrationInterval) {
        return lacks(settings::kIslands);
    }
    return field.setting == &settings::kFitness && lacks(settings::kFitness);
}

LearnSettings learnSettingsFrom(JsonSectionReader learn) {
    LearnSettings settings;
    settings.stroke = classFrom(learn);
    for (const LearnSettingField& field : learnSettingFields()) {
        if (savedBefore(field, learn)) {
            learn.find(field.name());  // an interval without islands is known, and ignored
            continue;                  // the LearnSettings default, or the fallback below
        }
        readSettingField(learn, field, settings);
    }
    // Projects saved before the fitness was stored were saved by a studio that learnt with the
    // paper's fitness alone.
    if (!learn.has(settings::kFitness.name())) {
        settings.fitness = FitnessKind::Paper;
    }
    learn.rejectUnknownKeys();
    return settings;
}

json entriesJson(const std::vector<StudioProjectEntry>& entries) {
    json list = json::array();
    for (const StudioProjectEntry& entry : entries) {
        list.push_back({{"class", classId(entry.stroke)}, {"file", entry.file}});
    }
    return list;
}

// Seeds as text: the Qt studio read JSON numbers as doubles, which would round a large seed.
json learnJson(const LearnSettings& settings) {
    json learn = settingFieldsJson<json>(learnSettingFields(), settings, SeedForm::Text);
    learn["class"] = classId(settings.stroke);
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
        {"training", settingFieldsJson<json>(trainingFields(), training, SeedForm::Text)},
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
    JsonSectionReader project(document, where, AbsentKey::IsRefused);
    project.string("format", kFormat);
    project.integer("version", kVersion, kVersionRow);
    project.choice("dataset", kDataset, {kDataset});  // the only dataset a version-1 project names
    StudioProjectManifest manifest;
    manifest.learnSettings = learnSettingsFrom(project.section("learn"));
    readSettingFields(project.section("training"), trainingFields(), manifest.trainingOptions);
    manifest.evaluators = entriesFrom(project, "evaluators");
    for (std::size_t i = 0; i < manifest.evaluators.size(); ++i) {
        for (std::size_t j = 0; j < i; ++j) {
            if (manifest.evaluators[j].stroke == manifest.evaluators[i].stroke) {
                throw InputError(where + ": \"evaluators\" names two evaluators of class \"" +
                                 classId(manifest.evaluators[i].stroke) + "\" (entries " +
                                 std::to_string(j + 1) + " and " + std::to_string(i + 1) + ")");
            }
        }
    }
    manifest.runs = entriesFrom(project, "runs");
    if (project.has("practice")) {  // absent from projects saved before practice was kept
        JsonSectionReader practice = project.section("practice");
        manifest.practiceFile = relativeFile(practice);
        practice.rejectUnknownKeys();
    }
    project.rejectUnknownKeys();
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
