// SPDX-License-Identifier: Apache-2.0
#include "pipeline/run_config.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/json_reading.h"
#include "core/settings_table.h"
#include "pipeline/run_config_presets.h"

namespace calligraphy {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

namespace {

using settings::kMaxSeed;

std::string describe(const Json& value) {
    std::string text = value.dump();
    if (text.size() > 40) {
        text = text.substr(0, 37) + "...";
    }
    return text;
}

std::string formatNumber(double value) {
    std::ostringstream text;
    text << value;
    return text.str();
}

// Reads one JSON object of the configuration, remembering which keys it consumed so that the
// rest can be reported as unknown.
class Section {
  public:
    Section(const Json& object, std::string prefix, const std::string& source)
        : object_(object), prefix_(std::move(prefix)), source_(source) {}

    const std::string& source() const { return source_; }
    std::string key(const std::string& name) const { return prefix_ + name; }

    [[noreturn]] void fail(const std::string& name, const std::string& expectation,
                           const Json& value) const {
        throw InputError(source_ + ": \"" + key(name) + "\" must be " + expectation + ", got " +
                         describe(value));
    }

    const Json* find(const std::string& name) {
        known_.insert(name);
        const auto it = object_.find(name);
        return it == object_.end() ? nullptr : &*it;
    }

    long long integer(const std::string& name, long long fallback, long long low, long long high) {
        const Json* value = find(name);
        if (value == nullptr) {
            return fallback;
        }
        // The message states the bound that was crossed ("≥ 4"), or the whole range for a
        // value that is not an integer at all.
        const std::string range = high >= kMaxSeed ? "an integer ≥ " + std::to_string(low)
                                                   : "an integer in " + std::to_string(low) +
                                                         " … " + std::to_string(high);
        if (!value->is_number_integer()) {
            fail(name, range, *value);
        }
        // Unsigned values beyond int64 are out of range anyway.
        if (value->is_number_unsigned() && value->get<std::uint64_t>() > std::uint64_t(high)) {
            fail(name, "an integer ≤ " + std::to_string(high), *value);
        }
        const auto number = value->get<long long>();
        if (number < low) {
            fail(name, "an integer ≥ " + std::to_string(low), *value);
        }
        if (number > high) {
            fail(name, "an integer ≤ " + std::to_string(high), *value);
        }
        return number;
    }

    // A number in [low, high] (or (low, high] when lowOpen).
    double number(const std::string& name, double fallback, double low, double high, bool lowOpen) {
        const Json* value = find(name);
        if (value == nullptr) {
            return fallback;
        }
        const std::string expectation = "a number in " + std::string(lowOpen ? "(" : "[") +
                                        formatNumber(low) + ", " + formatNumber(high) + "]";
        if (!value->is_number()) {
            fail(name, expectation, *value);
        }
        const double number = value->get<double>();
        if (!std::isfinite(number) || number > high || number < low || (lowOpen && number == low)) {
            fail(name, expectation, *value);
        }
        return number;
    }

    bool boolean(const std::string& name, bool fallback) {
        const Json* value = find(name);
        if (value == nullptr) {
            return fallback;
        }
        if (!value->is_boolean()) {
            fail(name, "true or false", *value);
        }
        return value->get<bool>();
    }

    std::string string(const std::string& name, const std::string& fallback) {
        const Json* value = find(name);
        if (value == nullptr) {
            return fallback;
        }
        if (!value->is_string()) {
            fail(name, "a string", *value);
        }
        return value->get<std::string>();
    }

    std::string choice(const std::string& name, const std::string& fallback,
                       const std::vector<std::string>& choices) {
        const Json* value = find(name);
        if (value == nullptr) {
            return fallback;
        }
        std::string expectation;
        for (const std::string& c : choices) {
            expectation += (expectation.empty() ? "" : " or ") + ("\"" + c + "\"");
        }
        if (!value->is_string() ||
            std::find(choices.begin(), choices.end(), value->get<std::string>()) == choices.end()) {
            fail(name, expectation, *value);
        }
        return value->get<std::string>();
    }

    // A row of core/settings_table.h, read by the last part of its key (this section holds the
    // rest), with the row's default and range.
    long long integer(const Setting& setting) {
        return integer(nameOf(setting), setting.integerDefault, setting.integerMinimum,
                       setting.integerMaximum);
    }
    double number(const Setting& setting) {
        return number(nameOf(setting), setting.numberDefault, setting.numberMinimum,
                      setting.numberMaximum, setting.minimumExcluded);
    }
    bool boolean(const Setting& setting) {
        return boolean(nameOf(setting), setting.booleanDefault);
    }
    std::string choice(const Setting& setting) {
        return choice(nameOf(setting), setting.choiceDefault(), setting.choiceList());
    }

    // A nested object; an absent one reads as empty (all defaults).
    Section section(const std::string& name) {
        static const Json kEmpty = Json::object();
        const Json* value = find(name);
        if (value != nullptr && !value->is_object()) {
            fail(name, "an object", *value);
        }
        return Section(value == nullptr ? kEmpty : *value, key(name) + ".", source_);
    }

    // Unknown keys are errors: a misspelt key must not silently fall back to its default.
    void rejectUnknownKeys() const {
        for (auto it = object_.begin(); it != object_.end(); ++it) {
            if (known_.count(it.key()) == 0) {
                std::string known;
                for (const std::string& k : known_) {
                    known += (known.empty() ? "" : ", ") + k;
                }
                throw InputError(
                    source_ + ": \"" + key(it.key()) + "\" is not a known key (" +
                    (prefix_.empty() ? "top level" : prefix_.substr(0, prefix_.size() - 1)) +
                    " keys: " + known + ")");
            }
        }
    }

  private:
    std::string nameOf(const Setting& setting) const {
        const std::string name(setting.name());
        if (key(name) != setting.key) {
            throw std::logic_error("setting " + std::string(setting.key) + " read in section " +
                                   prefix_);
        }
        return name;
    }

    const Json& object_;
    std::string prefix_;
    std::string source_;
    std::set<std::string> known_;
};

std::vector<StrokeClass> readClasses(Section& top) {
    std::vector<StrokeClass> all;
    for (const StrokeClassInfo& info : strokeClassTable()) {
        all.push_back(info.stroke);
    }
    const Json* value = top.find("classes");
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
    for (const Json& item : *value) {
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
    const Json document = parseOutsideJson(text, source);
    if (!document.is_object()) {
        throw InputError(source + ": must be a JSON object, got " + describe(document));
    }
    RunConfig config;
    Section top(document, "", source);
    top.choice("format", "calligraphy-run-config", {"calligraphy-run-config"});
    top.integer("version", 1, 1, 1);
    config.description = top.string("description", "");
    config.classes = readClasses(top);
    config.seed = static_cast<std::uint64_t>(top.integer(settings::kSeed));
    config.dataset = top.string("dataset", "embedded");
    if (config.dataset.empty()) {
        top.fail("dataset", "\"embedded\" or the path of a dataset file", Json(config.dataset));
    }
    if (config.dataset != "embedded") {
        config.dataset = resolvePath(config.dataset, baseFolder);
    }

    Section evaluator = top.section("evaluator");
    EvaluatorConfig& e = config.evaluator;
    e.epochs = static_cast<int>(evaluator.integer(settings::kEvaluatorEpochs));
    e.batch = static_cast<int>(evaluator.integer(settings::kEvaluatorBatch));
    e.patience = static_cast<int>(evaluator.integer(settings::kEvaluatorPatience));
    e.learningRate = evaluator.number(settings::kEvaluatorLearningRate);
    e.validationFraction = evaluator.number(settings::kEvaluatorValidationFraction);
    e.cache = resolvePath(evaluator.string("cache", ""), baseFolder);
    evaluator.rejectUnknownKeys();

    Section classifier = top.section("classifier");
    ClassifierConfig& k = config.classifier;
    k.epochs = static_cast<int>(classifier.integer(settings::kClassifierEpochs));
    k.perType = static_cast<int>(classifier.integer(settings::kClassifierPerType));
    k.fakes = static_cast<int>(classifier.integer(settings::kClassifierFakes));
    classifier.rejectUnknownKeys();

    Section verification = top.section("verification");
    VerificationConfig& v = config.verification;
    v.strokesPerGrade =
        static_cast<int>(verification.integer(settings::kVerificationStrokesPerGrade));
    v.seed = static_cast<std::uint64_t>(verification.integer(settings::kVerificationSeed));
    verification.rejectUnknownKeys();

    Section learning = top.section("learning");
    LearningConfig& l = config.learning;
    l.points = static_cast<int>(learning.integer(settings::kPoints));
    l.population = static_cast<int>(learning.integer(settings::kPopulation));
    l.generations = static_cast<int>(learning.integer(settings::kGenerations));
    l.samples = static_cast<int>(learning.integer(settings::kSamples));
    l.F = learning.number(settings::kF);
    l.Cr = learning.number(settings::kCr);
    l.writer = writerKindFromName(learning.choice(settings::kWriter));
    l.order = pointOrderFromName(learning.choice(settings::kOrder));
    l.fitness = fitnessKindFromName(learning.choice(settings::kFitness));
    l.islands = static_cast<int>(learning.integer(settings::kIslands));
    l.migrationInterval = static_cast<int>(learning.integer(settings::kMigrationInterval));
    l.checkpointEvery = static_cast<int>(learning.integer(settings::kCheckpointEvery));
    learning.rejectUnknownKeys();

    Section gallery = top.section("gallery");
    config.gallery.count = static_cast<int>(gallery.integer(settings::kGalleryCount));
    config.gallery.styles = static_cast<int>(gallery.integer(settings::kGalleryStyles));
    gallery.rejectUnknownKeys();

    Section render = top.section("render");
    RenderConfig& r = config.render;
    r.enabled = render.boolean(settings::kRenderEnabled);
    r.width = static_cast<int>(render.integer(settings::kRenderWidth));
    r.height = static_cast<int>(render.integer(settings::kRenderHeight));
    r.moment = render.number(settings::kRenderMoment);
    render.rejectUnknownKeys();

    Section characters = top.section("characters");
    config.characters.enabled = characters.boolean(settings::kCharactersEnabled);
    config.characters.text = characters.string("text", config.characters.text);
    config.characters.refine = characters.boolean(settings::kCharactersRefine);
    characters.rejectUnknownKeys();

    Section report = top.section("report");
    config.report.title = report.string("title", config.report.title);
    config.report.inkOnPaper = report.boolean(settings::kReportInkOnPaper);
    report.rejectUnknownKeys();

    Section practice = top.section("practice");
    config.practice.missesBeforeHint =
        static_cast<int>(practice.integer(settings::kPracticeMissesBeforeHint));
    practice.rejectUnknownKeys();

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
    const EvaluatorConfig& e = config.evaluator;
    const LearningConfig& l = config.learning;
    return Json{
        {"format", "calligraphy-run-config"},
        {"version", 1},
        {"description", config.description},
        {"classes", classes},
        {"seed", config.seed},
        {"dataset", config.dataset},
        {"evaluator",
         {{"epochs", e.epochs},
          {"batch", e.batch},
          {"patience", e.patience},
          {"learning_rate", e.learningRate},
          {"validation_fraction", e.validationFraction},
          {"cache", e.cache}}},
        {"classifier",
         {{"epochs", config.classifier.epochs},
          {"per_type", config.classifier.perType},
          {"fakes", config.classifier.fakes}}},
        {"verification",
         {{"strokes_per_grade", config.verification.strokesPerGrade},
          {"seed", config.verification.seed}}},
        {"learning",
         {{"points", l.points},
          {"population", l.population},
          {"generations", l.generations},
          {"samples", l.samples},
          {"F", l.F},
          {"Cr", l.Cr},
          {"writer", writerKindName(l.writer)},
          {"order", pointOrderName(l.order)},
          {"fitness", fitnessKindName(l.fitness)},
          {"islands", l.islands},
          {"migration_interval", l.migrationInterval},
          {"checkpoint_every", l.checkpointEvery}}},
        {"gallery", {{"count", config.gallery.count}, {"styles", config.gallery.styles}}},
        {"render",
         {{"enabled", config.render.enabled},
          {"width", config.render.width},
          {"height", config.render.height},
          {"moment", config.render.moment}}},
        {"characters",
         {{"enabled", config.characters.enabled},
          {"text", config.characters.text},
          {"refine", config.characters.refine}}},
        {"report", {{"title", config.report.title}, {"ink_on_paper", config.report.inkOnPaper}}},
        {"practice", {{"misses_before_hint", config.practice.missesBeforeHint}}},
    };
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
