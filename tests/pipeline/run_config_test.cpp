// SPDX-License-Identifier: Apache-2.0
// The main job's configuration: the presets are what the manual (docs/configuration.md) promises,
// and every bad value is refused with a message that names its key.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "core/settings_table.h"
#include "pipeline/run_config.h"
#include "strokes/dataset_file.h"
#include "strokes/training_sets.h"
#include "support/test_files.h"

using namespace calligraphy;
using calligraphy::testing::contains;
using calligraphy::testing::errorMessage;

namespace {

std::string errorFor(const std::string& json) {
    return errorMessage<InputError>(
        [&] { parseRunConfig(json, "config bad.json", std::filesystem::current_path()); });
}

}  // namespace

TEST(RunConfig, ThePaperPresetHasThePapersSettings) {
    const RunConfig paper = presetRunConfig("paper");
    EXPECT_EQ(paper.classes.size(), 9u);
    EXPECT_EQ(paper.learning.points, 6);
    EXPECT_EQ(paper.learning.population, 60);
    EXPECT_EQ(paper.learning.generations, 2000);
    EXPECT_DOUBLE_EQ(paper.learning.F, 0.9);
    EXPECT_DOUBLE_EQ(paper.learning.Cr, 0.6);
    EXPECT_EQ(paper.learning.samples, 8);
    EXPECT_EQ(paper.learning.writer, WriterKind::Kinematic);
    EXPECT_EQ(paper.evaluator.epochs, 40);  // the full training of train-evaluator
    EXPECT_EQ(paper.evaluator.patience, 6);
    EXPECT_EQ(paper.gallery.count, 25);
}

TEST(RunConfig, TheQuickPresetIsTheSamePipelineSmaller) {
    const RunConfig quick = presetRunConfig("quick");
    const RunConfig paper = presetRunConfig("paper");
    EXPECT_EQ(quick.classes, paper.classes);
    EXPECT_EQ(quick.learning.points, paper.learning.points);
    EXPECT_DOUBLE_EQ(quick.learning.F, paper.learning.F);
    EXPECT_DOUBLE_EQ(quick.learning.Cr, paper.learning.Cr);
    EXPECT_LT(quick.learning.generations * quick.learning.population * quick.learning.samples,
              paper.learning.generations * paper.learning.population * paper.learning.samples / 10);
    EXPECT_NE(
        errorMessage<InputError>([] { presetRunConfig("slow"); }).find("quick, paper, characters"),
        std::string::npos);
}

// The characters preset learns every stroke type the shipped data can teach, at the
// quick preset's settings: the list in characters.json is exactly the learnable types.
TEST(RunConfig, TheCharactersPresetLearnsEveryLearnableTypeQuickly) {
    const RunConfig characters = presetRunConfig("characters");
    const RunConfig quick = presetRunConfig("quick");
    EXPECT_EQ(characters.classes, learnableStrokeTypes(defaultDataset()));
    EXPECT_GT(characters.classes.size(), 25u);
    EXPECT_EQ(characters.learning.generations, quick.learning.generations);
    EXPECT_EQ(characters.learning.population, quick.learning.population);
    EXPECT_EQ(characters.evaluator.epochs, quick.evaluator.epochs);
    EXPECT_TRUE(characters.characters.enabled);
}

TEST(RunConfig, AnEmptyObjectTakesEveryDefault) {
    const RunConfig config = parseRunConfig("{}", "config empty.json", "/tmp");
    EXPECT_EQ(config.classes.size(), 9u);
    EXPECT_EQ(config.learning.population, 60);
    EXPECT_EQ(config.dataset, "embedded");
    EXPECT_EQ(config.verification.strokesPerGrade, 100);
    EXPECT_TRUE(config.render.enabled);
}

TEST(RunConfig, ClassesKeepThePapersOrderAndPathsResolveAgainstTheConfigFolder) {
    const RunConfig config = parseRunConfig(
        R"({"classes": ["na", "heng"], "dataset": "data/strokes.csds",
            "evaluator": {"cache": "../cache"}})",
        "config c.json", "/work/configs");
    ASSERT_EQ(config.classes.size(), 2u);
    EXPECT_EQ(config.classes[0], StrokeClass::Heng);
    EXPECT_EQ(config.classes[1], StrokeClass::Na);
    EXPECT_EQ(config.dataset, "/work/configs/data/strokes.csds");
    EXPECT_EQ(config.evaluator.cache, "/work/cache");
}

TEST(RunConfig, EachBadValueNamesItsKey) {
    // The manual's example, word for word.
    EXPECT_EQ(errorFor(R"({"learning": {"population": 2}})"),
              "config bad.json: \"learning.population\" must be an integer in 4 … 100000, got 2");
    const std::pair<const char*, const char*> cases[] = {
        {R"({"learning": {"population": 60.5}})", "\"learning.population\" must be an integer"},
        {R"({"learning": {"population": "60"}})", "\"learning.population\""},
        {R"({"learning": {"generations": 0}})", "\"learning.generations\""},
        {R"({"learning": {"points": 1}})", "\"learning.points\""},
        {R"({"learning": {"samples": -1}})", "\"learning.samples\""},
        {R"({"learning": {"F": 0}})", "\"learning.F\" must be a number in (0, 2]"},
        {R"({"learning": {"F": 2.5}})", "\"learning.F\""},
        {R"({"learning": {"Cr": 1.5}})", "\"learning.Cr\" must be a number in [0, 1]"},
        {R"({"learning": {"writer": "laser"}})", "\"learning.writer\" must be \"kinematic\" or"},
        {R"({"learning": {"order": "random"}})", "\"learning.order\""},
        {R"({"learning": {"checkpoint_every": 0}})", "\"learning.checkpoint_every\""},
        {R"({"learning": {"populaton": 20}})", "\"learning.populaton\" is not a known key"},
        {R"({"learning": 5})", "\"learning\" must be an object"},
        {R"({"evaluator": {"epochs": 0}})", "\"evaluator.epochs\""},
        {R"({"evaluator": {"batch": 5000}})", "\"evaluator.batch\""},
        {R"({"evaluator": {"patience": true}})", "\"evaluator.patience\""},
        {R"({"evaluator": {"learning_rate": 0}})", "\"evaluator.learning_rate\""},
        {R"({"evaluator": {"validation_fraction": 0.9}})", "\"evaluator.validation_fraction\""},
        {R"({"evaluator": {"cache": 3}})", "\"evaluator.cache\" must be a string"},
        {R"({"verification": {"strokes_per_grade": 1000}})", "\"verification.strokes_per_grade\""},
        {R"({"gallery": {"count": 2}})", "\"gallery.count\""},
        {R"({"gallery": {"styles": 1}})", "\"gallery.styles\""},
        {R"({"render": {"moment": 1.5}})", "\"render.moment\""},
        {R"({"render": {"width": 10}})", "\"render.width\""},
        {R"({"render": {"enabled": "yes"}})", "\"render.enabled\" must be true or false"},
        {R"({"report": {"ink_on_paper": 1}})", "\"report.ink_on_paper\""},
        {R"({"report": {"colour": "red"}})", "\"report.colour\" is not a known key"},
        {R"({"seed": -1})", "\"seed\""},
        {R"({"seed": 18446744073709551615})", "\"seed\""},
        {R"({"classes": ["heng", "nosuch"]})", "\"classes\" must be \"all\" (the nine classes) or"},
        {R"({"classes": ["heng", "heng"]})", "\"classes\""},
        {R"({"classes": []})", "\"classes\""},
        {R"({"classes": "some"})", "\"classes\""},
        {R"({"dataset": ""})", "\"dataset\""},
        {R"({"version": 2})", "\"version\""},
        {R"({"format": "other"})", "\"format\""},
        {R"({"generations": 100})", "\"generations\" is not a known key (top level"},
    };
    for (const auto& [json, expected] : cases) {
        const std::string message = errorFor(json);
        EXPECT_TRUE(contains(message, expected)) << json << " → " << message;
        EXPECT_TRUE(contains(message, "config bad.json")) << message;
    }
}

TEST(RunConfig, NotJsonOrNotAnObjectIsRefused) {
    EXPECT_TRUE(contains(errorFor("{"), "not valid JSON"));
    EXPECT_TRUE(contains(errorFor("[1, 2]"), "must be a JSON object"));
    EXPECT_TRUE(contains(errorMessage<InputError>([] { loadRunConfig("/no/such/config.json"); }),
                         "/no/such/config.json"));
}

TEST(RunConfig, TheCanonicalTextRoundTripsAndDifferencesAreNamed) {
    const RunConfig quick = presetRunConfig("quick");
    const RunConfig again =
        parseRunConfig(runConfigJson(quick), "config again.json", std::filesystem::current_path());
    EXPECT_EQ(runConfigJson(again), runConfigJson(quick));
    EXPECT_EQ(firstConfigDifference(quick, again), "");
    RunConfig other = quick;
    other.learning.generations += 1;
    EXPECT_EQ(firstConfigDifference(quick, other), "learning.generations");
    other = quick;
    other.classes.pop_back();
    EXPECT_EQ(firstConfigDifference(quick, other), "classes");
}

// The rules the run configuration once held alone, or not at all, before it shared the studio
// project's reader (core/json_section_reader.h).
TEST(RunConfig, KeysFollowTheStudioProjectsRules) {
    // A seed may be its decimal text, as project.json writes it (it had to be a JSON integer).
    EXPECT_EQ(parseRunConfig(R"({"seed": "4611686018427387904"})", "c", ".").seed,
              std::uint64_t{1} << 62);
    EXPECT_EQ(parseRunConfig(R"({"verification": {"seed": "7"}})", "c", ".").verification.seed, 7u);
    EXPECT_TRUE(contains(errorFor(R"({"seed": "7x"})"),
                         "\"seed\" must be an integer in 0 … 4611686018427387904"));
    // An integral double is not an integer here either.
    EXPECT_EQ(
        errorFor(R"({"learning": {"population": 60.0}})"),
        "config bad.json: \"learning.population\" must be an integer in 4 … 100000, got 60.0");
    // A refusal names the whole range, not only the bound that was crossed.
    EXPECT_EQ(errorFor(R"({"learning": {"points": 40}})"),
              "config bad.json: \"learning.points\" must be an integer in 2 … 32, got 40");
}

// config.json is one loop over the bound fields: every row of the table is a key of it, once,
// under its section, and reads back as itself.
TEST(RunConfig, EveryRowOfTheTableIsAKeyOfConfigJson) {
    const nlohmann::json written = nlohmann::json::parse(runConfigJson(RunConfig()));
    for (const Setting* setting : settings::allSettings()) {
        const std::string key(setting->key);
        const auto dot = key.find('.');
        const nlohmann::json& section =
            dot == std::string::npos ? written : written.at(key.substr(0, dot));
        EXPECT_TRUE(section.contains(std::string(setting->name()))) << key;
    }
    const RunConfig back = parseRunConfig(runConfigJson(RunConfig()), "c", ".");
    EXPECT_EQ(firstConfigDifference(back, RunConfig()), "");
}
