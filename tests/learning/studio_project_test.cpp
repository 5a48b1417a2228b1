// SPDX-License-Identifier: Apache-2.0
// The studio's project folder (learning/studio_project.h): project.json's parser and printer,
// the folder written and read back with its evaluator and runs, and every refusal naming the
// key and the reason.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <string>
#include <utility>
#include <vector>

#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/settings_table.h"
#include "evaluation/model_file.h"
#include "learning/learn_checkpoint.h"
#include "learning/learn_setting_fields.h"
#include "learning/studio_project.h"
#include "support/short_run.h"
#include "support/test_files.h"

using namespace calligraphy;
using calligraphy::testing::contains;
using calligraphy::testing::errorMessage;
using calligraphy::testing::freshFolder;

namespace {

// A real run's state: a short run with an untrained evaluator (enough for the files).
const LearnState& realState() {
    static const LearnState state = calligraphy::testing::shortPaperRun(4, 4, 1, 1);
    return state;
}

StudioProjectManifest someManifest() {
    StudioProjectManifest manifest;
    LearnSettings& learn = manifest.learnSettings;
    learn.stroke = StrokeClass::HengZheGou;
    learn.generations = 150;
    learn.populationSize = 30;
    learn.samples = 4;
    learn.points = 7;
    learn.F = 0.85;
    learn.Cr = 0.3;
    learn.seed = settings::kMaxSeed;  // the table's largest seed survives (as text)
    learn.order = PointOrder::SortedXY;
    learn.writer = WriterKind::Simulated;
    learn.fitness = FitnessKind::Class;
    learn.islands = 3;
    learn.migrationInterval = 15;
    manifest.trainingOptions.maxEpochs = 12;
    manifest.trainingOptions.patience = 3;
    manifest.trainingOptions.seed = 9;
    manifest.evaluators = {{StrokeClass::Na, "models/na.cae"}};
    manifest.runs = {{StrokeClass::Na, "runs/01-na.checkpoint"}};
    return manifest;
}

std::string refusal(const std::string& text) {
    return errorMessage<InputError>([&] { parseStudioProjectJson(text, "P/project.json"); });
}

// `good` with the first `from` replaced by `to` (which must be there).
std::string edited(const std::string& from, const std::string& to) {
    std::string text = studioProjectJson(someManifest());
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

}  // namespace

TEST(StudioProject, ProjectJsonReadsBackWhatItPrints) {
    const StudioProjectManifest manifest = someManifest();
    const StudioProjectManifest back = parseStudioProjectJson(studioProjectJson(manifest), "p");
    const LearnSettings& a = manifest.learnSettings;
    const LearnSettings& b = back.learnSettings;
    EXPECT_EQ(b.stroke, a.stroke);
    EXPECT_EQ(b.generations, a.generations);
    EXPECT_EQ(b.populationSize, a.populationSize);
    EXPECT_EQ(b.samples, a.samples);
    EXPECT_EQ(b.points, a.points);
    EXPECT_EQ(b.F, a.F);
    EXPECT_EQ(b.Cr, a.Cr);
    EXPECT_EQ(b.seed, a.seed);
    EXPECT_EQ(b.order, a.order);
    EXPECT_EQ(b.writer, a.writer);
    EXPECT_EQ(b.fitness, FitnessKind::Class);
    EXPECT_EQ(b.islands, 3);
    EXPECT_EQ(b.migrationInterval, 15);
    EXPECT_EQ(back.trainingOptions.maxEpochs, 12);
    EXPECT_EQ(back.trainingOptions.patience, 3);
    EXPECT_EQ(back.trainingOptions.seed, 9u);
    ASSERT_EQ(back.evaluators.size(), 1u);
    EXPECT_EQ(back.evaluators[0].file, "models/na.cae");
    ASSERT_EQ(back.runs.size(), 1u);
    EXPECT_EQ(back.runs[0].stroke, StrokeClass::Na);
    EXPECT_EQ(back.runs[0].file, "runs/01-na.checkpoint");
    EXPECT_EQ(b, a);  // every field, those added after this test included

    LearnSettings paper = a;  // the other fitness survives too
    paper.fitness = FitnessKind::Paper;
    StudioProjectManifest paperManifest = manifest;
    paperManifest.learnSettings = paper;
    EXPECT_EQ(parseStudioProjectJson(studioProjectJson(paperManifest), "p").learnSettings, paper);
}

// Every learning setting of the table is a key of project.json's "learn" (by its name, as
// run.json names it under "learning"), so that a saved project reopens on the same settings.
// The checkpoint interval is not a run's setting: the studio saves its runs with the project.
TEST(StudioProject, StoresEveryLearningSettingOfTheTable) {
    const nlohmann::json document = nlohmann::json::parse(studioProjectJson(someManifest()));
    const nlohmann::json& learn = document.at("learn");
    EXPECT_TRUE(learn.contains(std::string(settings::kSeed.name())));
    int learning = 0;
    for (const Setting* setting : settings::allSettings()) {
        if (setting->key.substr(0, 9) != "learning." || setting == &settings::kCheckpointEvery) {
            continue;
        }
        ++learning;
        EXPECT_TRUE(learn.contains(std::string(setting->name()))) << setting->key;
    }
    EXPECT_GE(learning, 11);
}

// What the studio wrote before the reader left Qt (QJsonDocument::toJson: four-space indent,
// sorted keys, integral numbers without a fraction) still opens.
// The binding the project's "learn" section loops over (learning/learn_setting_fields.h):
// every setting a run holds bound once, to a member of the row's type.
TEST(StudioProject, EveryRunSettingOfTheTableIsBoundOnce) {
    std::vector<const Setting*> expected{&settings::kSeed};
    for (const Setting* setting : settings::allSettings()) {
        if (setting->key.substr(0, 9) == "learning." && setting != &settings::kCheckpointEvery) {
            expected.push_back(setting);
        }
    }
    std::vector<const Setting*> bound;
    for (const LearnSettingField& field : learnSettingFields()) {
        bound.push_back(field.setting);
        const int accessors = (field.integer != nullptr) + (field.seed != nullptr) +
                              (field.number != nullptr) + (field.choiceName != nullptr);
        EXPECT_EQ(accessors, 1) << field.setting->key;
        switch (field.setting->type) {
            case SettingType::Integer:
                EXPECT_TRUE(field.integer != nullptr || field.seed != nullptr)
                    << field.setting->key;
                break;
            case SettingType::Number:
                EXPECT_NE(field.number, nullptr) << field.setting->key;
                break;
            case SettingType::Choice:
                EXPECT_TRUE(field.choiceName != nullptr && field.setChoice != nullptr)
                    << field.setting->key;
                break;
            case SettingType::Boolean:
                ADD_FAILURE() << field.setting->key << ": no run setting is a boolean";
                break;
        }
    }
    EXPECT_EQ(bound, expected);
}

TEST(StudioProject, ReadsTheProjectJsonQtWrote) {
    const std::string qtWritten = R"({
    "dataset": "embedded",
    "evaluators": [
        {
            "class": "heng",
            "file": "models/heng.cae"
        }
    ],
    "format": "calligraphy-studio-project",
    "learn": {
        "Cr": 0.6,
        "F": 0.9,
        "class": "heng",
        "generations": 2000,
        "order": "as-given",
        "points": 6,
        "population": 60,
        "samples": 8,
        "seed": "1",
        "writer": "kinematic"
    },
    "runs": [
    ],
    "training": {
        "maxEpochs": 40,
        "patience": 6,
        "seed": "1"
    },
    "version": 1
}
)";
    const StudioProjectManifest manifest = parseStudioProjectJson(qtWritten, "p");
    EXPECT_EQ(manifest.learnSettings.generations, 2000);
    EXPECT_EQ(manifest.learnSettings.F, 0.9);
    EXPECT_EQ(manifest.learnSettings.islands, 1);  // saved before the island model
    // Saved before projects stored the fitness, when the studio learnt with the paper's only.
    EXPECT_EQ(manifest.learnSettings.fitness, FitnessKind::Paper);
    EXPECT_EQ(manifest.trainingOptions.maxEpochs, 40);
    ASSERT_EQ(manifest.evaluators.size(), 1u);
    EXPECT_EQ(manifest.evaluators[0].stroke, StrokeClass::Heng);
    EXPECT_TRUE(manifest.runs.empty());
}

TEST(StudioProject, BadProjectJsonNamesTheKeyAndTheReason) {
    const std::string seedRange = "must be an integer in 0 … 4611686018427387904";
    const std::vector<std::pair<std::string, std::string>> cases = {
        {"{", "not valid JSON"},
        {"[1]", "not a calligraphy studio project"},
        {R"({"format": 1})", "not a calligraphy studio project"},
        {R"({"format": "calligraphy-studio-project"})", "\"version\" is missing"},
        {edited("\"version\": 1", "\"version\": 2"),
         "\"version\" must be an integer in 1 … 1, got 2"},
        {edited("\"version\": 1", "\"version\": \"1\""), "\"version\" must be an integer"},
        {edited("\"embedded\"", "\"mine\""), "\"dataset\" must be \"embedded\", got \"mine\""},
        {edited("\"learn\": {", "\"learn\": 1, \"x\": {"), "\"learn\" must be an object, got 1"},
        {edited("\"generations\": 150", "\"generations\": 0"),
         "\"learn.generations\" must be an integer in 1 … 100000000, got 0"},
        {edited("\"generations\": 150", "\"generations\": 1e999"), "not valid JSON"},
        {edited("\"generations\": 150", "\"generations\": 1.5"),
         "\"learn.generations\" must be an integer"},
        {edited("\"generations\": 150", "\"generations\": 99999999999999999999"),
         "\"learn.generations\" must be an integer in 1 … 100000000"},
        {edited("\"population\": 30", "\"population\": -4"),
         "\"learn.population\" must be an integer in 4 … 100000, got -4"},
        {edited("\"samples\": 4", "\"samples\": \"4\""), "\"learn.samples\" must be an integer"},
        {edited("\"points\": 7", "\"points\": 1001"),
         "\"learn.points\" must be an integer in 2 … 32, got 1001"},
        {edited("\"F\": 0.85", "\"F\": 3"), "\"learn.F\" must be a number in (0, 2], got 3"},
        {edited("\"Cr\": 0.3", "\"Cr\": null"),
         "\"learn.Cr\" must be a number in [0, 1], got null"},
        {edited("\"seed\": \"4611686018427387904\"", "\"seed\": \"18446744073709551616\""),
         "\"learn.seed\" " + seedRange},
        {edited("\"seed\": \"4611686018427387904\"", "\"seed\": \"-1\""),
         "\"learn.seed\" " + seedRange},
        {edited("\"seed\": \"4611686018427387904\"", "\"seed\": \"\""),
         "\"learn.seed\" " + seedRange},
        {edited("\"seed\": \"4611686018427387904\"", "\"seed\": true"),
         "\"learn.seed\" " + seedRange},
        {edited("\"sorted-xy\"", "\"random\""),
         "\"learn.order\" must be \"as-given\" or \"sorted-xy\", got \"random\""},
        {edited("\"simulated\"", "\"laser\""),
         "\"learn.writer\" must be \"kinematic\" or \"simulated\", got \"laser\""},
        {edited("\"fitness\": \"class\"", "\"fitness\": \"best\""),
         "\"learn.fitness\" must be \"class\" or \"paper\", got \"best\""},
        {edited("\"fitness\": \"class\"", "\"fitness\": 1"), "\"learn.fitness\" must be"},
        {edited("\"seed\": \"4611686018427387904\"", "\"seed\": \"4611686018427387905\""),
         "\"learn.seed\" " + seedRange},
        {edited("\"seed\": \"9\"", "\"seed\": \"18446744073709551615\""),
         "\"training.seed\" " + seedRange},
        {edited("\"class\": \"hengzhegou\"", "\"class\": \"bogus\""),
         "\"learn.class\" must be \"heng\" or"},
        {edited("\"maxEpochs\": 12", "\"maxEpochs\": 0"),
         "\"training.maxEpochs\" must be an integer in 1 … 100000, got 0"},
        {edited("\"patience\": 3", "\"patience\": true"),
         "\"training.patience\" must be an integer"},
        {edited("\"seed\": \"9\"", "\"seed\": \"9x\""), "\"training.seed\" must be"},
        {edited("\"evaluators\": [", "\"evaluators\": {}, \"x\": ["),
         "\"evaluators\" must be an array of objects"},
        {edited("\"models/na.cae\"", "\"/etc/passwd\""),
         "\"evaluators[1].file\" is an absolute path"},
        {edited("\"models/na.cae\"", "\"../other/na.cae\""), "climbs out of the project folder"},
        {edited("\"models/na.cae\"", "\"\""), "\"evaluators[1].file\" is empty"},
        {edited("\"models/na.cae\"", "\"models/na\\u0000.cae\""), "contains a NUL character"},
        {edited("\"runs/01-na.checkpoint\"", "3"), "\"runs[1].file\" must be a string, got 3"},
        {edited("\"class\": \"na\",\n      \"file\": \"runs", "\"file\": \"runs"),
         "\"runs[1].class\" is missing"},
        {edited("\"models/na.cae\"\n    }",
                "\"models/na.cae\"\n    }, {\"class\": \"na\", "
                "\"file\": \"models/b.cae\"}"),
         "names two evaluators of class \"na\" (entries 1 and 2)"},
    };
    for (const auto& [text, expected] : cases) {
        const std::string message = refusal(text);
        EXPECT_TRUE(contains(message, "P/project.json")) << text << "\n→ " << message;
        EXPECT_TRUE(contains(message, expected)) << text << "\n→ " << message;
    }
}

TEST(StudioProject, AFolderWrittenReadsBackWithItsEvaluatorAndRuns) {
    const auto folder = freshFolder("studio-project-round-trip");
    StudioProject project;
    StrokeEvaluator evaluator(StrokeClass::Na);
    project.evaluators[StrokeClass::Na] =
        std::make_shared<const std::vector<std::uint8_t>>(encodeEvaluator(evaluator));
    project.runs = {realState(), realState()};
    project.learnSettings = someManifest().learnSettings;
    project.trainingOptions.maxEpochs = 7;
    writeStudioProject(folder / "p", project);
    EXPECT_TRUE(std::filesystem::is_regular_file(folder / "p" / "runs" / "02-na.checkpoint"));

    const StudioProject back = readStudioProject(folder / "p");
    ASSERT_EQ(back.evaluators.count(StrokeClass::Na), 1u);
    EXPECT_EQ(*back.evaluators.at(StrokeClass::Na), *project.evaluators.at(StrokeClass::Na));
    ASSERT_EQ(back.runs.size(), 2u);
    EXPECT_EQ(encodeCheckpoint(back.runs[1]), encodeCheckpoint(realState()));
    EXPECT_EQ(back.learnSettings.seed, project.learnSettings.seed);
    EXPECT_EQ(back.trainingOptions.maxEpochs, 7);

    // A checkpoint of another class under a run's entry is named, not loaded as that class.
    const std::vector<std::uint8_t> json = readFileBytes(folder / "p" / "project.json");
    StudioProjectManifest manifest =
        parseStudioProjectJson(std::string(json.begin(), json.end()), "p");
    manifest.runs[0].stroke = StrokeClass::Heng;
    writeFileAtomically(folder / "p" / "project.json", studioProjectJson(manifest));
    const std::string message = errorMessage<InputError>([&] { readStudioProject(folder / "p"); });
    EXPECT_TRUE(contains(message,
                         "01-na.checkpoint: holds a run of class \"na\", project.json "
                         "says \"heng\""))
        << message;
}

TEST(StudioProject, AFolderWithoutProjectJsonOrWithBrokenFilesIsNamed) {
    const auto folder = freshFolder("studio-project-missing");
    EXPECT_TRUE(contains(errorMessage<InputError>([&] { readStudioProject(folder); }),
                         "project.json: no such file (not a studio project folder)"));

    StudioProject project;
    project.runs = {realState()};
    writeStudioProject(folder, project);
    std::filesystem::remove(folder / "runs" / "01-na.checkpoint");
    EXPECT_TRUE(contains(errorMessage<InputError>([&] { readStudioProject(folder); }),
                         "01-na.checkpoint: no such file"));
    writeFileAtomically(folder / "runs" / "01-na.checkpoint", std::string("not a checkpoint"));
    EXPECT_TRUE(
        contains(errorMessage<InputError>([&] { readStudioProject(folder); }), "01-na.checkpoint"));
}

// The rules project.json once held alone, or not at all, before it shared the run
// configuration's reader (core/json_section_reader.h): each refused or accepted as run.json does.
TEST(StudioProject, KeysFollowTheRunConfigurationsRules) {
    // An unknown key is refused, not ignored: a misspelt key must not fall back to its default.
    EXPECT_TRUE(contains(
        refusal(edited("\"generations\": 150", "\"generations\": 150, \"generatons\": 150")),
        "P/project.json: \"learn.generatons\" is not a known key (learn keys:"));
    EXPECT_TRUE(contains(refusal(edited("\"patience\": 3", "\"patience\": 3, \"batch\": 8")),
                         "\"training.batch\" is not a known key"));
    EXPECT_TRUE(contains(refusal(edited("\"version\": 1", "\"version\": 1, \"extra\": 1")),
                         "\"extra\" is not a known key (top level"));
    EXPECT_TRUE(contains(
        refusal(edited("\"file\": \"models/na.cae\"", "\"file\": \"models/na.cae\", \"size\": 3")),
        "\"evaluators[1].size\" is not a known key"));
    // An integral double is not an integer (it was read as one).
    EXPECT_TRUE(contains(refusal(edited("\"generations\": 150", "\"generations\": 150.0")),
                         "\"learn.generations\" must be an integer in 1 … 100000000, got 150.0"));
    // A number is held to its row's range by the reader, naming the key and the range (the
    // learner's own check named neither the file's key nor "(0, 2]").
    EXPECT_TRUE(contains(refusal(edited("\"Cr\": 0.3", "\"Cr\": 1.5")),
                         "P/project.json: \"learn.Cr\" must be a number in [0, 1], got 1.5"));
    // A seed may be a JSON integer as well as its decimal text (it had to be text).
    const StudioProjectManifest manifest = parseStudioProjectJson(
        edited("\"seed\": \"4611686018427387904\"", "\"seed\": 4611686018427387904"), "p");
    EXPECT_EQ(manifest.learnSettings.seed, std::uint64_t{1} << 62);
    // The practice section is read by the same rules.
    StudioProjectManifest withPractice = someManifest();
    withPractice.practiceFile = "practice.json";
    std::string practice = studioProjectJson(withPractice);
    EXPECT_EQ(parseStudioProjectJson(practice, "p").practiceFile, "practice.json");
    practice.replace(practice.find("\"file\": \"practice.json\""), 23,
                     "\"file\": \"practice.json\", \"kept\": 1");
    EXPECT_TRUE(contains(errorMessage<InputError>([&] { parseStudioProjectJson(practice, "P"); }),
                         "P: \"practice.kept\" is not a known key"));
    // A migration interval saved without islands is known (and ignored, as before).
    std::string noIslands = edited("\"islands\": 3,", "");
    EXPECT_EQ(parseStudioProjectJson(noIslands, "p").learnSettings.islands, 1);
}
