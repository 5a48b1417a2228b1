// SPDX-License-Identifier: Apache-2.0
// The one table of settings (core/settings_table.h): the configuration reader takes every row's
// key with the row's default and range, the engine's structs default to the rows, and
// docs/configuration.md's settings table says what the rows say. (tests/e2e/settings_bounds_test
// checks the batch command line against the same rows.)

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "core/settings_table.h"
#include "evaluation/evaluator_training.h"
#include "learning/stroke_learner.h"
#include "learning/stroke_type_training.h"
#include "pipeline/run_config.h"
#include "support/test_files.h"

using namespace calligraphy;
using calligraphy::testing::contains;
using calligraphy::testing::errorMessage;
using Json = nlohmann::json;

namespace {

// {"learning": {"points": value}} for "learning.points".
Json configWith(const Setting& setting, const Json& value) {
    Json config = Json::object();
    Json* node = &config;
    std::string_view key = setting.key;
    for (auto dot = key.find('.'); dot != std::string_view::npos; dot = key.find('.')) {
        node = &(*node)[std::string(key.substr(0, dot))];
        key = key.substr(dot + 1);
    }
    (*node)[std::string(key)] = value;
    return config;
}

// The value runConfigJson writes for the setting's key after reading `value`.
Json readBack(const Setting& setting, const Json& value) {
    const RunConfig config = parseRunConfig(configWith(setting, value).dump(), "config test.json",
                                            std::filesystem::current_path());
    Json node = Json::parse(runConfigJson(config));
    std::string_view key = setting.key;
    for (auto dot = key.find('.'); dot != std::string_view::npos; dot = key.find('.')) {
        node = node.at(std::string(key.substr(0, dot)));
        key = key.substr(dot + 1);
    }
    return node.at(std::string(key));
}

std::string refusal(const Setting& setting, const Json& value) {
    return errorMessage<InputError>([&] {
        parseRunConfig(configWith(setting, value).dump(), "config test.json",
                       std::filesystem::current_path());
    });
}

// Accepted and kept, or refused naming the key.
void expectAccepted(const Setting& setting, const Json& value) {
    EXPECT_EQ(readBack(setting, value), value) << setting.key << " = " << value;
}
void expectRefused(const Setting& setting, const Json& value) {
    EXPECT_TRUE(contains(refusal(setting, value), "\"" + std::string(setting.key) + "\""))
        << setting.key << " = " << value << ": " << refusal(setting, value);
}

}  // namespace

TEST(SettingsTable, TheConfigurationAcceptsExactlyEachRowsRange) {
    for (const Setting* s : settings::allSettings()) {
        SCOPED_TRACE(std::string(s->key));
        switch (s->type) {
            case SettingType::Integer:
                expectAccepted(*s, s->integerMinimum);
                expectAccepted(*s, s->integerMaximum);
                expectAccepted(*s, s->integerDefault);
                expectRefused(*s, s->integerMinimum - 1);
                expectRefused(*s, s->integerMaximum + 1);
                if (s == &settings::kSeed || s == &settings::kVerificationSeed) {
                    // A seed may be written as its decimal text (core/json_section_reader.h).
                    EXPECT_EQ(readBack(*s, "1"), 1) << s->key;
                    expectRefused(*s, "1x");
                } else {
                    expectRefused(*s, "1");
                }
                break;
            case SettingType::Number:
                if (s->minimumExcluded) {
                    expectRefused(*s, s->numberMinimum);
                } else {
                    expectAccepted(*s, s->numberMinimum);
                }
                expectAccepted(*s, s->numberMaximum);
                expectAccepted(*s, s->numberDefault);
                expectRefused(*s, s->numberMinimum - 0.01);
                expectRefused(*s, s->numberMaximum + 0.01);
                break;
            case SettingType::Choice:
                for (const std::string& choice : s->choiceList()) {
                    expectAccepted(*s, choice);
                }
                expectRefused(*s, "bogus");
                break;
            case SettingType::Boolean:
                expectAccepted(*s, true);
                expectAccepted(*s, false);
                expectRefused(*s, "yes");
                break;
        }
    }
}

TEST(SettingsTable, AnEmptyConfigurationTakesEveryRowsDefault) {
    for (const Setting* s : settings::allSettings()) {
        SCOPED_TRACE(std::string(s->key));
        const Json config = Json::parse(runConfigJson(RunConfig()));
        Json node = config;
        std::string_view key = s->key;
        for (auto dot = key.find('.'); dot != std::string_view::npos; dot = key.find('.')) {
            node = node.at(std::string(key.substr(0, dot)));
            key = key.substr(dot + 1);
        }
        node = node.at(std::string(key));
        std::ostringstream text;
        if (node.is_string()) {
            text << node.get<std::string>();
        } else if (node.is_number_float()) {
            text << node.get<double>();
        } else {
            text << node;
        }
        EXPECT_EQ(text.str(), s->defaultText());
    }
}

TEST(SettingsTable, TheEnginesSettingsDefaultToTheTable) {
    const LearnSettings learn;
    EXPECT_EQ(learn.points, settings::kPoints.integerDefault);
    EXPECT_EQ(learn.populationSize, settings::kPopulation.integerDefault);
    EXPECT_EQ(learn.generations, settings::kGenerations.integerDefault);
    EXPECT_EQ(learn.samples, settings::kSamples.integerDefault);
    EXPECT_EQ(learn.F, settings::kF.numberDefault);
    EXPECT_EQ(learn.Cr, settings::kCr.numberDefault);
    EXPECT_EQ(writerKindName(learn.writer), settings::kWriter.choiceDefault());
    EXPECT_EQ(pointOrderName(learn.order), settings::kOrder.choiceDefault());
    EXPECT_EQ(fitnessKindName(learn.fitness), settings::kFitness.choiceDefault());
    EXPECT_EQ(learn.islands, settings::kIslands.integerDefault);
    EXPECT_EQ(learn.migrationInterval, settings::kMigrationInterval.integerDefault);
    const LearningConfig config;
    EXPECT_EQ(writerKindName(config.writer), settings::kWriter.choiceDefault());
    EXPECT_EQ(pointOrderName(config.order), settings::kOrder.choiceDefault());
    EXPECT_EQ(fitnessKindName(config.fitness), settings::kFitness.choiceDefault());
    const DeSettings de;
    EXPECT_EQ(de.F, settings::kF.numberDefault);
    EXPECT_EQ(de.Cr, settings::kCr.numberDefault);
    EXPECT_EQ(de.islands, settings::kIslands.integerDefault);
    EXPECT_EQ(de.migrationInterval, settings::kMigrationInterval.integerDefault);
    const TrainingOptions evaluator;
    EXPECT_EQ(evaluator.maxEpochs, settings::kEvaluatorEpochs.integerDefault);
    EXPECT_EQ(evaluator.patience, settings::kEvaluatorPatience.integerDefault);
    EXPECT_EQ(evaluator.batchSize, settings::kEvaluatorBatch.integerDefault);
    const StrokeTypeTrainingOptions classifier;
    EXPECT_EQ(classifier.epochs, settings::kClassifierEpochs.integerDefault);
    EXPECT_EQ(static_cast<std::int64_t>(classifier.perLabel),
              settings::kClassifierPerType.integerDefault);
    EXPECT_EQ(static_cast<std::int64_t>(classifier.fakes),
              settings::kClassifierFakes.integerDefault);
}

TEST(SettingsTable, TheEnginesCheckRefusesWhatTheTableRefuses) {
    const auto refused = [](LearnSettings s) {
        return !errorMessage<InputError>([&] { checkLearnSettings(s); }).empty();
    };
    LearnSettings s;
    s.points = static_cast<int>(settings::kPoints.integerMaximum);
    s.samples = static_cast<int>(settings::kSamples.integerMaximum);
    s.populationSize = static_cast<int>(settings::kPopulation.integerMaximum);
    s.generations = static_cast<int>(settings::kGenerations.integerMaximum);
    s.islands = static_cast<int>(settings::kIslands.integerMaximum);
    s.migrationInterval = static_cast<int>(settings::kMigrationInterval.integerMaximum);
    EXPECT_FALSE(refused(s));
    for (int LearnSettings::*field : {&LearnSettings::points, &LearnSettings::samples,
                                      &LearnSettings::populationSize, &LearnSettings::generations,
                                      &LearnSettings::islands, &LearnSettings::migrationInterval}) {
        LearnSettings over = s;
        over.*field += 1;
        EXPECT_TRUE(refused(over));
    }
    LearnSettings noIsland;
    noIsland.islands = 0;
    EXPECT_TRUE(refused(noIsland));
}

// docs/configuration.md's settings table must hold each row as the table writes it (run
// `cmake --build <build-dir> --target calligraphy_update_docs`, or paste the rows printed on
// failure).
TEST(SettingsTable, TheManualsTableIsTheTable) {
    std::ifstream file(std::filesystem::path(CALLIGRAPHY_SOURCE_DIR) / "docs" / "configuration.md");
    const std::string readme((std::istreambuf_iterator<char>(file)),
                             std::istreambuf_iterator<char>());
    ASSERT_FALSE(readme.empty());
    std::istringstream rows(settings::markdownRows());
    bool all = true;
    for (std::string row; std::getline(rows, row);) {
        const bool found = contains(readme, row + "\n");
        EXPECT_TRUE(found) << row;
        all = all && found;
    }
    if (!all) {
        ADD_FAILURE() << "docs/configuration.md's rows should be:\n" << settings::markdownRows();
    }
}
