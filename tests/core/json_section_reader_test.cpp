// SPDX-License-Identifier: Apache-2.0
// The one reader of settings in JSON files (core/json_section_reader.h): each rule on its own,
// with the refusal naming the file, the full key and the allowed range. The files that use it
// test their own keys (tests/pipeline/run_config_test, tests/learning/studio_project_test).

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <string>

#include "core/errors.h"
#include "core/json_section_reader.h"
#include "core/setting_field_json.h"
#include "core/setting_fields.h"
#include "core/settings_table.h"
#include "support/test_files.h"

using namespace calligraphy;
using calligraphy::testing::errorMessage;
using nlohmann::json;

namespace {

// The learning.writer row's two choices, held as an enum as the engine holds them.
enum class Writer { Kinematic, Simulated };

// What reading `read` from the section "learning" of `text` throws ("" when nothing).
template <typename Read>
std::string refusal(const std::string& text, Read read,
                    AbsentKey absent = AbsentKey::TakesDefault) {
    const json document = json::parse(text);
    return errorMessage<InputError>([&] {
        JsonSectionReader top(document, "F.json", absent);
        JsonSectionReader learning = top.section("learning");
        read(learning);
        learning.rejectUnknownKeys();
    });
}

struct Sample {
    int population = 60;
    std::uint64_t seed = 1;
    double F = 0.9;
    bool enabled = true;
    std::string title = "t";
    Writer writer = Writer::Kinematic;
};

const char* writerName(Writer kind) {
    return kind == Writer::Kinematic ? "kinematic" : "simulated";
}
Writer writerFrom(const std::string& name) {
    return name == "kinematic" ? Writer::Kinematic : Writer::Simulated;
}

std::vector<SettingField<Sample>> sampleFields() {
    return SettingFields<Sample>()
        .integer(settings::kPopulation, &Sample::population)
        .seed(settings::kSeed, &Sample::seed)
        .number(settings::kF, &Sample::F)
        .boolean(settings::kRenderEnabled, &Sample::enabled)
        .text("title", &Sample::title)
        .choice(settings::kWriter, &Sample::writer, writerName, writerFrom)
        .list();
}

}  // namespace

TEST(JsonSectionReader, AnIntegerIsAJsonIntegerInTheRowsRange) {
    const auto population = [](JsonSectionReader& s) {
        s.integer("population", 60, settings::kPopulation);
    };
    EXPECT_EQ(refusal(R"({"learning": {"population": 4}})", population), "");
    EXPECT_EQ(refusal(R"({"learning": {"population": 2}})", population),
              "F.json: \"learning.population\" must be an integer in 4 … 100000, got 2");
    // An integral double is not an integer (the command line refuses "60.0" too).
    EXPECT_EQ(refusal(R"({"learning": {"population": 60.0}})", population),
              "F.json: \"learning.population\" must be an integer in 4 … 100000, got 60.0");
    EXPECT_EQ(refusal(R"({"learning": {"population": 18446744073709551615}})", population),
              "F.json: \"learning.population\" must be an integer in 4 … 100000, got "
              "18446744073709551615");
}

TEST(JsonSectionReader, ASeedIsAnIntegerOrItsDecimalText) {
    std::uint64_t read = 0;
    const auto seed = [&](JsonSectionReader& s) { read = s.seed("seed", 1, settings::kSeed); };
    EXPECT_EQ(refusal(R"({"learning": {"seed": 4611686018427387904}})", seed), "");
    EXPECT_EQ(read, std::uint64_t{1} << 62);
    EXPECT_EQ(refusal(R"({"learning": {"seed": "4611686018427387904"}})", seed), "");
    EXPECT_EQ(read, std::uint64_t{1} << 62);
    for (const char* bad :
         {R"("4611686018427387905")", R"("-1")", R"("")", R"("9x")", "-1", "1.5", "true"}) {
        EXPECT_NE(refusal(std::string(R"({"learning": {"seed": )") + bad + "}}", seed)
                      .find("F.json: \"learning.seed\" must be an integer in 0 … "
                            "4611686018427387904 (a number, or its decimal text), got"),
                  std::string::npos)
            << bad;
    }
}

TEST(JsonSectionReader, ANumberIsFiniteAndInTheRowsRange) {
    const auto f = [](JsonSectionReader& s) { s.number("F", 0.9, settings::kF); };
    EXPECT_EQ(refusal(R"({"learning": {"F": 2}})", f), "");
    EXPECT_EQ(refusal(R"({"learning": {"F": 0}})", f),
              "F.json: \"learning.F\" must be a number in (0, 2], got 0");
    EXPECT_EQ(refusal(R"({"learning": {"F": null}})", f),
              "F.json: \"learning.F\" must be a number in (0, 2], got null");
}

TEST(JsonSectionReader, AChoiceIsOneOfTheRowsNames) {
    const auto writer = [](JsonSectionReader& s) {
        s.choice("writer", "kinematic", settings::kWriter.choiceList());
    };
    EXPECT_EQ(refusal(R"({"learning": {"writer": "laser"}})", writer),
              "F.json: \"learning.writer\" must be \"kinematic\" or \"simulated\", got \"laser\"");
    EXPECT_EQ(refusal(R"({"learning": {"writer": 1}})", writer),
              "F.json: \"learning.writer\" must be \"kinematic\" or \"simulated\", got 1");
}

TEST(JsonSectionReader, AnUnknownKeyIsRefusedWithTheSectionsKeys) {
    const auto population = [](JsonSectionReader& s) {
        s.integer("population", 60, settings::kPopulation);
        s.number("F", 0.9, settings::kF);
    };
    EXPECT_EQ(refusal(R"({"learning": {"populaton": 20}})", population),
              "F.json: \"learning.populaton\" is not a known key (learning keys: F, population)");
}

TEST(JsonSectionReader, AnAbsentKeyTakesItsDefaultOrIsRefused) {
    int population = 0;
    const auto read = [&](JsonSectionReader& s) {
        population = static_cast<int>(s.integer("population", 60, settings::kPopulation));
    };
    EXPECT_EQ(refusal(R"({"learning": {}})", read), "");
    EXPECT_EQ(population, 60);
    EXPECT_EQ(refusal(R"({})", read), "");  // an absent section too
    EXPECT_EQ(refusal(R"({"learning": {}})", read, AbsentKey::IsRefused),
              "F.json: \"learning.population\" is missing (it must be an integer in 4 … 100000)");
    EXPECT_EQ(refusal(R"({})", read, AbsentKey::IsRefused),
              "F.json: \"learning\" is missing (it must be an object)");
    EXPECT_EQ(refusal(R"({"learning": 5})", read), "F.json: \"learning\" must be an object, got 5");
}

TEST(JsonSectionReader, ArraysOfObjectsAreKeyedByTheirPlace) {
    const json document = json::parse(R"({"runs": [{"file": "a"}, {"file": 3}]})");
    JsonSectionReader top(document, "F.json", AbsentKey::IsRefused);
    std::vector<JsonSectionReader> runs = top.objects("runs");
    ASSERT_EQ(runs.size(), 2u);
    EXPECT_EQ(runs[0].string("file", ""), "a");
    EXPECT_EQ(errorMessage<InputError>([&] { runs[1].string("file", ""); }),
              "F.json: \"runs[2].file\" must be a string, got 3");
    EXPECT_EQ(errorMessage<InputError>([&] { runs[1].string("class", ""); }),
              "F.json: \"runs[2].class\" is missing (it must be a string)");
}

// A struct's fields read and written by one loop each: what is written reads back, in order.
TEST(JsonSectionReader, SettingFieldsReadBackWhatTheyWrite) {
    Sample sample;
    sample.population = 7;
    sample.seed = std::uint64_t{1} << 62;
    sample.F = 0.25;
    sample.enabled = false;
    sample.title = "mine";
    sample.writer = Writer::Simulated;
    for (const SeedForm form : {SeedForm::Number, SeedForm::Text}) {
        const auto written =
            settingFieldsJson<nlohmann::ordered_json>(sampleFields(), sample, form);
        EXPECT_EQ(written.begin().key(), "population");
        EXPECT_EQ(written["seed"].is_string(), form == SeedForm::Text);
        const json document = json::parse(written.dump());
        Sample back;
        readSettingFields(JsonSectionReader(document, "F.json", AbsentKey::IsRefused),
                          sampleFields(), back);
        EXPECT_EQ(back.population, 7);
        EXPECT_EQ(back.seed, sample.seed);
        EXPECT_EQ(back.F, 0.25);
        EXPECT_FALSE(back.enabled);
        EXPECT_EQ(back.title, "mine");
        EXPECT_EQ(back.writer, Writer::Simulated);
    }
    // Absent keys keep the member's value when they take defaults.
    const json empty = json::object();
    Sample defaults;
    readSettingFields(JsonSectionReader(empty, "F.json", AbsentKey::TakesDefault), sampleFields(),
                      defaults);
    EXPECT_EQ(defaults.population, 60);
    EXPECT_EQ(defaults.title, "t");
}
