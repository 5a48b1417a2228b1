// SPDX-License-Identifier: Apache-2.0
// The text a user gives, and the benchmark set: bad text is a clear error naming what and why.

#include <gtest/gtest.h>

#include <set>

#include "characters/benchmark_set.h"
#include "characters/character_text.h"
#include "core/errors.h"
#include "strokes/dataset_file.h"
#include "support/test_files.h"

namespace calligraphy {
namespace {

using testing::errorMessage;

TEST(CharacterText, ReadsTheCharactersInOrderSkippingSpaces) {
    const StrokeDataset& dataset = defaultDataset();
    const auto characters = parseCharacterText(dataset, "永 字\n乙");
    ASSERT_EQ(characters.size(), 3u);
    EXPECT_EQ(dataset.characters()[characters[0]].utf8(), "永");
    EXPECT_EQ(dataset.characters()[characters[1]].utf8(), "字");
    EXPECT_EQ(dataset.characters()[characters[2]].utf8(), "乙");
    EXPECT_EQ(codepointLabel(U'永'), "U+6C38");
}

TEST(CharacterText, BadTextIsAClearError) {
    const StrokeDataset& dataset = defaultDataset();
    const auto message = [&](const std::string& text) {
        return errorMessage<InputError>([&] { parseCharacterText(dataset, text); });
    };
    EXPECT_NE(message("").find("empty"), std::string::npos);
    EXPECT_NE(message("  \n").find("empty"), std::string::npos);
    const std::string latin = message("永a");
    EXPECT_NE(latin.find("character 2"), std::string::npos) << latin;
    EXPECT_NE(latin.find("\"a\" (U+0061)"), std::string::npos) << latin;
    EXPECT_NE(latin.find("not in the dataset"), std::string::npos) << latin;
    // hanzi-writer-data draws 濛 with 17 strokes and cnchar names 16, so the shipped dataset
    // leaves it out (心, with no stroke of the nine classes, is in it).
    EXPECT_NE(message("濛").find("U+6FDB"), std::string::npos);
    EXPECT_EQ(parseCharacterText(dataset, "心").size(), 1u);
    std::string long_text;
    for (int i = 0; i < 10000; ++i) {
        long_text += "永";
    }
    const std::string tooLong = message(long_text);
    EXPECT_NE(tooLong.find("10000 characters"), std::string::npos) << tooLong;
    EXPECT_NE(message("\xe6\xb0").find("invalid UTF-8 at byte 1"), std::string::npos);
    EXPECT_NE(message("\xff").find("invalid UTF-8"), std::string::npos);
}

TEST(BenchmarkSet, YongThenRichestThenRandomTestCharacters) {
    const StrokeDataset& dataset = defaultDataset();
    const auto set = characterBenchmarkSet(dataset);
    ASSERT_EQ(set.size(), 201u);
    EXPECT_EQ(dataset.characters()[set[0]].utf8(), "永");
    EXPECT_EQ(std::set<std::uint32_t>(set.begin(), set.end()).size(), set.size());
    for (std::size_t i = 1; i < set.size(); ++i) {
        EXPECT_EQ(dataset.characters()[set[i]].split, Split::Test);
    }
    // The richest come first, in order of stroke count; the random ones are no richer.
    for (std::size_t i = 2; i <= 100; ++i) {
        EXPECT_GE(dataset.characters()[set[i - 1]].strokes.size(),
                  dataset.characters()[set[i]].strokes.size());
    }
    for (std::size_t i = 101; i < set.size(); ++i) {
        EXPECT_LE(dataset.characters()[set[i]].strokes.size(),
                  dataset.characters()[set[100]].strokes.size());
    }
    EXPECT_EQ(characterBenchmarkSet(dataset), set);  // seeded
}

}  // namespace
}  // namespace calligraphy
