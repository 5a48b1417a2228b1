// SPDX-License-Identifier: Apache-2.0
#include "pipeline/run_config.h"

#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/json_reading.h"
#include "core/json_section_reader.h"
#include "core/setting_field_json.h"
#include "core/setting_fields.h"
#include "core/settings_table.h"
#include "pipeline/run_config_presets.h"

namespace calligraphy {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

namespace {

// The configuration's own version key: 1 is the only one.
constexpr Setting kVersion = integerSetting("version", "", 1, 1, 1, "");

// Each section of the configuration is one of RunConfig's structs with its keys bound to the
// struct's members, in the file's key order: reading a section and writing it are each one loop.
const std::vector<SettingField<EvaluatorConfig>>& evaluatorFields() {
    static const auto fields =
        SettingFields<EvaluatorConfig>()
            .integer(settings::kEvaluatorEpochs, &EvaluatorConfig::epochs)
            .integer(settings::kEvaluatorBatch, &EvaluatorConfig::batch)
            .integer(settings::kEvaluatorPatience, &EvaluatorConfig::patience)
            .number(settings::kEvaluatorLearningRate, &EvaluatorConfig::learningRate)
            .number(settings::kEvaluatorValidationFraction, &EvaluatorConfig::validationFraction)
            .text("cache", &EvaluatorConfig::cache)
            .list();
    return fields;
}

const std::vector<SettingField<ClassifierConfig>>& classifierFields() {
    static const auto fields =
        SettingFields<ClassifierConfig>()
            .integer(settings::kClassifierEpochs, &ClassifierConfig::epochs)
            .integer(settings::kClassifierPerType, &ClassifierConfig::perType)
            .integer(settings::kClassifierFakes, &ClassifierConfig::fakes)
            .list();
    return fields;
}

const std::vector<SettingField<VerificationConfig>>& verificationFields() {
    static const auto fields =
        SettingFields<VerificationConfig>()
            .integer(settings::kVerificationStrokesPerGrade, &VerificationConfig::strokesPerGrade)
            .seed(settings::kVerificationSeed, &VerificationConfig::seed)
            .list();
    return fields;
}

const std::vector<SettingField<LearningConfig>>& learningFields() {
    static const auto fields =
        SettingFields<LearningConfig>()
            .integer(settings::kPoints, &LearningConfig::points)
            .integer(settings::kPopulation, &LearningConfig::population)
            .integer(settings::kGenerations, &LearningConfig::generations)
            .integer(settings::kSamples, &LearningConfig::samples)
            .number(settings::kF, &LearningConfig::F)
            .number(settings::kCr, &LearningConfig::Cr)
            .choice(settings::kWriter, &LearningConfig::writer, writerKindName, writerKindFromName)
            .choice(settings::kOrder, &LearningConfig::order, pointOrderName, pointOrderFromName)
            .choice(settings::kFitness, &LearningConfig::fitness, fitnessKindName,
                    fitnessKindFromName)
            .integer(settings::kIslands, &LearningConfig::islands)
            .integer(settings::kMigrationInterval, &LearningConfig::migrationInterval)
            .integer(settings::kCheckpointEvery, &LearningConfig::checkpointEvery)
            .list();
    return fields;
}

const std::vector<SettingField<GalleryConfig>>& galleryFields() {
    static const auto fields = SettingFields<GalleryConfig>()
                                   .integer(settings::kGalleryCount, &GalleryConfig::count)
                                   .integer(settings::kGalleryStyles, &GalleryConfig::styles)
                                   .list();
    return fields;
}

const std::vector<SettingField<RenderConfig>>& renderFields() {
    static const auto fields = SettingFields<RenderConfig>()
                                   .boolean(settings::kRenderEnabled, &RenderConfig::enabled)
                                   .integer(settings::kRenderWidth, &RenderConfig::width)
                                   .integer(settings::kRenderHeight, &RenderConfig::height)
                                   .number(settings::kRenderMoment, &RenderConfig::moment)
                                   .list();
    return fields;
}

const std::vector<SettingField<CharactersConfig>>& charactersFields() {
    static const auto fields =
        SettingFields<CharactersConfig>()
            .boolean(settings::kCharactersEnabled, &CharactersConfig::enabled)
            .text("text", &CharactersConfig::text)
            .boolean(settings::kCharactersRefine, &CharactersConfig::refine)
            .list();
    return fields;
}

const std::vector<SettingField<ReportConfig>>& reportFields() {
    static const auto fields = SettingFields<ReportConfig>()
                                   .text("title", &ReportConfig::title)
                                   .boolean(settings::kReportInkOnPaper, &ReportConfig::inkOnPaper)
                                   .list();
    return fields;
}

const std::vector<SettingField<PracticeConfig>>& practiceFields() {
    static const auto fields =
        SettingFields<PracticeConfig>()
            .integer(settings::kPracticeMissesBeforeHint, &PracticeConfig::missesBeforeHint)
            .list();
    return fields;
}

// Calls visit(name, section struct, its fields) for every section, in the file's order: the one
// list of sections that reading and writing share. `Config` is RunConfig or const RunConfig.
template <typename Config, typename Visit>
void forEachSection(Config& config, Visit&& visit) {
    visit("evaluator", config.evaluator, evaluatorFields());
    visit("classifier", config.classifier, classifierFields());
    visit("verification", config.verification, verificationFields());
    visit("learning", config.learning, learningFields());
    visit("gallery", config.gallery, galleryFields());
    visit("render", config.render, renderFields());
    visit("characters", config.characters, charactersFields());
    visit("report", config.report, reportFields());
    visit("practice", config.practice, practiceFields());
}

std::vector<StrokeClass> readClasses(JsonSectionReader& top) {
    std::vector<StrokeClass> all;
    for (const StrokeClassInfo& info : strokeClassTable()) {
        all.push_back(info.stroke);
    }
    const nlohmann::json* value = top.find("classes");
    if (value == nullptr || (value->is_string() && value->get<std::string>() == "all")) {
        return all;
    }
    std::string ids;
    for (const StrokeClassInfo& info : strokeTypeTable()) {
        ids += (ids.empty() ? "" : ", ") + std::string(info.id);
    }
    const std::string expectation =
        "\"all\" (the nine classes) or a non-empty array of distinct class or stroke type ids (" +
        ids + ")";
    if (!value->is_array() || value->empty()) {
        top.fail("classes", expectation, *value);
    }
    std::vector<bool> chosen(kStrokeTypeCount, false);
    for (const nlohmann::json& item : *value) {
        const auto stroke = item.is_string() ? strokeClassFromId(item.get<std::string>())
                                             : std::optional<StrokeClass>{};
        if (!stroke || chosen[static_cast<std::size_t>(*stroke)]) {
            top.fail("classes", expectation, item);
        }
        chosen[static_cast<std::size_t>(*stroke)] = true;
    }
    std::vector<StrokeClass> classes;  // the table's order, whatever order the file lists
    for (const StrokeClassInfo& info : strokeTypeTable()) {
        if (chosen[static_cast<std::size_t>(info.stroke)]) {
            classes.push_back(info.stroke);
        }
    }
    return classes;
}

std::string resolvePath(const std::string& path, const fs::path& baseFolder) {
    if (path.empty() || fs::path(path).is_absolute()) {
        return path;
    }
    return (baseFolder / path).lexically_normal().string();
}

}  // namespace

RunConfig::RunConfig() {
    for (const StrokeClassInfo& info : strokeClassTable()) {
        classes.push_back(info.stroke);
    }
}

RunConfig parseRunConfig(const std::string& text, const std::string& source,
                         const fs::path& baseFolder) {
    const nlohmann::json document = parseOutsideJson(text, source);
    RunConfig config;
    JsonSectionReader top(document, source, AbsentKey::TakesDefault);
    top.choice("format", "calligraphy-run-config", {"calligraphy-run-config"});
    top.integer("version", 1, kVersion);
    config.description = top.string("description", "");
    config.classes = readClasses(top);
    config.seed = top.seed(settings::kSeed.name(), config.seed, settings::kSeed);
    config.dataset = top.string("dataset", "embedded");
    if (config.dataset.empty()) {
        top.fail("dataset", "\"embedded\" or the path of a dataset file",
                 nlohmann::json(config.dataset));
    }
    if (config.dataset != "embedded") {
        config.dataset = resolvePath(config.dataset, baseFolder);
    }
    forEachSection(config, [&](const char* name, auto& section, const auto& fields) {
        readSettingFields(top.section(name), fields, section);
    });
    config.evaluator.cache = resolvePath(config.evaluator.cache, baseFolder);
    top.rejectUnknownKeys();
    return config;
}

RunConfig loadRunConfig(const fs::path& file) {
    const std::string where = "config " + file.string();
    return parseRunConfig(readOutsideText(file, where), where, file.parent_path());
}

std::vector<std::string> presetNames() {
    return {"quick", "paper", "characters"};
}

std::string presetRunConfigText(std::string_view name) {
    if (name == "quick") {
        return kQuickPresetText;
    }
    if (name == "paper") {
        return kPaperPresetText;
    }
    if (name == "characters") {
        return kCharactersPresetText;
    }
    throw InputError("unknown preset '" + std::string(name) +
                     "' (known: quick, paper, characters)");
}

RunConfig presetRunConfig(std::string_view name) {
    return parseRunConfig(presetRunConfigText(name), "config " + std::string(name) + ".json",
                          fs::current_path());
}

namespace {

Json toJson(const RunConfig& config) {
    Json classes = Json::array();
    for (const StrokeClass stroke : config.classes) {
        classes.push_back(std::string(strokeClassInfo(stroke).id));
    }
    Json json{
        {"format", "calligraphy-run-config"},
        {"version", 1},
        {"description", config.description},
        {"classes", classes},
        {std::string(settings::kSeed.name()), config.seed},
        {"dataset", config.dataset},
    };
    forEachSection(config, [&](const char* name, const auto& section, const auto& fields) {
        json[name] = settingFieldsJson<Json>(fields, section, SeedForm::Number);
    });
    return json;
}

std::string firstDifference(const Json& a, const Json& b, const std::string& prefix) {
    if (a.is_object() && b.is_object()) {
        for (auto it = a.begin(); it != a.end(); ++it) {
            const auto other = b.find(it.key());
            if (other == b.end()) {
                return prefix + it.key();
            }
            const std::string found = firstDifference(*it, *other, prefix + it.key() + ".");
            if (!found.empty()) {
                return found;
            }
        }
        return "";
    }
    return a == b ? "" : prefix.substr(0, prefix.size() - 1);
}

}  // namespace

std::string runConfigJson(const RunConfig& config) {
    return toJson(config).dump(2) + "\n";
}

std::string firstConfigDifference(const RunConfig& a, const RunConfig& b) {
    return firstDifference(toJson(a), toJson(b), "");
}

LearnSettings learnSettingsFor(const RunConfig& config, StrokeClass stroke) {
    const LearningConfig& l = config.learning;
    LearnSettings settings;
    settings.stroke = stroke;
    settings.generations = l.generations;
    settings.populationSize = l.population;
    settings.samples = l.samples;
    settings.points = l.points;
    settings.F = l.F;
    settings.Cr = l.Cr;
    settings.seed = config.seed;
    settings.order = l.order;
    settings.writer = l.writer;
    settings.fitness = l.fitness;
    settings.islands = l.islands;
    settings.migrationInterval = l.migrationInterval;
    return settings;
}

}  // namespace calligraphy
