// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "core/atomic_file.h"
#include "core/errors.h"
#include "strokes/dataset_file.h"
#include "support/test_files.h"

using namespace calligraphy;
using calligraphy::testing::contains;

namespace {

// A small real dataset: the first characters of the shipped one.
StrokeDataset smallDataset(std::size_t characters) {
    const StrokeDataset& full = defaultDataset();
    std::vector<CharacterRecord> records(full.characters().begin(),
                                         full.characters().begin() + static_cast<long>(characters));
    return StrokeDataset(full.provenance(), full.strokeNames(), records);
}

std::string decodeError(const std::vector<std::uint8_t>& bytes) {
    return calligraphy::testing::errorMessage<InputError>(
        [&] { decodeDataset(bytes, "test.csds"); });
}

}  // namespace

TEST(DatasetFile, ShippedCountsPerClassAndSplit) {
    // The shipped resources/dataset/strokes.csds (hanzi-writer-data 2.0.1, cnchar-order
    // 3.2.6): these are the real strokes of each class on each side of the split. A change
    // here means the data, the rules or the split changed — update docs/dataset.md's tables too.
    const StrokeDataset& dataset = defaultDataset();
    EXPECT_EQ(dataset.characters().size(), 6807u);
    EXPECT_EQ(dataset.provenance().at("usable-characters"), "6807");
    EXPECT_EQ(dataset.provenance().at("npm:hanzi-writer-data"), "2.0.1");
    const std::array<std::pair<std::size_t, std::size_t>, kStrokeClassCount> expected{{
        {16295, 3893},  // heng
        {2642, 631},    // duanpie
        {3154, 742},    // changpie
        {1724, 433},    // na
        {557, 135},     // hengpie
        {581, 130},     // shuwangou
        {1350, 294},    // hengzhegou
        {224, 46},      // shuzhezhegou
        {145, 29},      // hengxiegou
    }};
    for (const StrokeClassInfo& info : strokeClassTable()) {
        const auto [train, test] = expected[static_cast<std::size_t>(info.stroke)];
        EXPECT_EQ(dataset.strokesOf(info.stroke, Split::Train).size(), train) << info.id;
        EXPECT_EQ(dataset.strokesOf(info.stroke, Split::Test).size(), test) << info.id;
    }
}

// Every usable character of the sources (as many cnchar names as hanzi-writer-data strokes:
// 6,807 of hanzi-writer-data's 9,574) is in the shipped file, also those with no stroke of the
// nine classes, such as 出 and 心: each of their strokes has a type of its own.
TEST(DatasetFile, KeepsEveryUsableCharacterWithItsStrokesTyped) {
    const StrokeDataset& dataset = defaultDataset();
    EXPECT_EQ(std::to_string(dataset.characters().size()),
              dataset.provenance().at("usable-characters"));
    EXPECT_EQ(dataset.strokeCount(), 72547u);
    std::size_t untyped = 0, withoutClass = 0;
    for (const CharacterRecord& character : dataset.characters()) {
        bool hasClass = false;
        for (const StrokeRecord& stroke : character.strokes) {
            untyped += stroke.type ? 0 : 1;
            hasClass = hasClass || stroke.stroke.has_value();
        }
        withoutClass += hasClass ? 0 : 1;
    }
    EXPECT_EQ(untyped, 0u);
    EXPECT_EQ(withoutClass, 22u);

    const auto typesOf = [&](const char* utf8) {
        std::vector<std::string> ids;
        const auto index = dataset.findCharacter(utf8);
        EXPECT_TRUE(index.has_value()) << utf8 << " is not in the dataset";
        if (index) {
            for (const StrokeRecord& stroke : dataset.characters()[*index].strokes) {
                EXPECT_FALSE(stroke.stroke.has_value()) << utf8;
                ids.push_back(stroke.type ? strokeClassId(*stroke.type) : "-");
            }
        }
        return ids;
    };
    EXPECT_EQ(typesOf("出"), (std::vector<std::string>{"shuwan", "shu", "shu", "shuwan", "shu"}));
    EXPECT_EQ(typesOf("心"), (std::vector<std::string>{"zuodian", "wogou", "dian", "dian"}));
}

TEST(DatasetFile, EncodeDecodeRoundTripIsExact) {
    const StrokeDataset original = smallDataset(300);
    const std::vector<std::uint8_t> bytes = encodeDataset(original);
    const StrokeDataset decoded = decodeDataset(bytes, "round trip");
    ASSERT_EQ(decoded.characters().size(), original.characters().size());
    EXPECT_EQ(decoded.strokeNames(), original.strokeNames());
    EXPECT_EQ(decoded.provenance(), original.provenance());
    for (std::size_t c = 0; c < original.characters().size(); ++c) {
        const CharacterRecord& a = original.characters()[c];
        const CharacterRecord& b = decoded.characters()[c];
        ASSERT_EQ(a.codepoint, b.codepoint);
        ASSERT_EQ(a.split, b.split);
        ASSERT_EQ(a.strokes.size(), b.strokes.size());
        for (std::size_t s = 0; s < a.strokes.size(); ++s) {
            EXPECT_TRUE(a.strokes[s].outline == b.strokes[s].outline);
            EXPECT_EQ(a.strokes[s].stroke, b.strokes[s].stroke);
            EXPECT_EQ(a.strokes[s].nameIndex, b.strokes[s].nameIndex);
            ASSERT_EQ(a.strokes[s].median.size(), b.strokes[s].median.size());
        }
    }
    EXPECT_EQ(encodeDataset(decoded), bytes);
}

TEST(DatasetFile, SaveWritesAtomicallyAndLoads) {
    const auto folder = calligraphy::testing::freshFolder("dataset-file");
    const auto path = folder / "nested" / "small.csds";
    saveDatasetFile(smallDataset(20), path);
    EXPECT_EQ(loadDatasetFile(path).characters().size(), 20u);
    // No temporary files left beside it.
    std::size_t files = 0;
    for ([[maybe_unused]] const auto& entry :
         std::filesystem::directory_iterator(path.parent_path())) {
        ++files;
    }
    EXPECT_EQ(files, 1u);
    std::filesystem::remove_all(folder);
}

TEST(DatasetFile, TruncatedFileIsAClearError) {
    const std::vector<std::uint8_t> bytes = encodeDataset(smallDataset(5));
    for (const std::size_t size :
         {std::size_t{0}, std::size_t{7}, std::size_t{15}, bytes.size() / 2, bytes.size() - 1}) {
        const std::string error =
            decodeError({bytes.begin(), bytes.begin() + static_cast<long>(size)});
        EXPECT_TRUE(contains(error, "test.csds")) << error;
        EXPECT_TRUE(contains(error, "truncated") || contains(error, "bad magic"))
            << size << ": " << error;
    }
}

TEST(DatasetFile, CorruptByteIsDetectedByTheChecksum) {
    std::vector<std::uint8_t> bytes = encodeDataset(smallDataset(5));
    bytes[bytes.size() / 2] ^= 0x40;
    EXPECT_TRUE(contains(decodeError(bytes), "checksum")) << decodeError(bytes);
}

TEST(DatasetFile, WrongMagicOrVersionIsNamed) {
    std::vector<std::uint8_t> bytes = encodeDataset(smallDataset(2));
    std::vector<std::uint8_t> otherVersion = bytes;
    otherVersion[8] = 2;
    EXPECT_TRUE(contains(decodeError(otherVersion), "version 2 is not supported"))
        << decodeError(otherVersion);
    std::vector<std::uint8_t> text(bytes.begin(), bytes.end());
    text[0] = '{';
    EXPECT_TRUE(contains(decodeError(text), "not a Calligraphy Studio dataset"))
        << decodeError(text);
}

TEST(DatasetFile, MissingFileIsNamed) {
    try {
        loadDatasetFile("/nonexistent/strokes.csds");
        FAIL();
    } catch (const InputError& error) {
        EXPECT_TRUE(contains(error.what(), "/nonexistent/strokes.csds")) << error.what();
        EXPECT_TRUE(contains(error.what(), "no such file")) << error.what();
    }
}

TEST(DatasetFile, ImpossibleContentBehindAValidChecksumIsRejected) {
    // Even a file whose checksum matches (a bug in another writer, not a bit flip) must not be
    // misread: an unknown class byte is caught by validation.
    const StrokeDataset dataset = smallDataset(1);
    std::vector<std::uint8_t> bytes = encodeDataset(dataset);
    // Patch each byte in turn (with a fixed-up checksum) until one lands on a class byte.
    bool sawValidationError = false;
    for (std::size_t i = 20; i < bytes.size() && !sawValidationError; ++i) {
        std::vector<std::uint8_t> patched = bytes;
        patched[i] = 200;
        calligraphy::testing::resealChecksum(patched);
        const std::string error = decodeError(patched);
        sawValidationError = contains(error, "unknown stroke class");
    }
    EXPECT_TRUE(sawValidationError);
}

// Only valid UTF-8 decodes (RFC 3629); an overlong form, a surrogate or a code point
// beyond U+10FFFF is invalid, not a character "not in the dataset".
TEST(Utf8, OnlyValidSequencesDecode) {
    EXPECT_EQ(decodeSingleUtf8("a").value_or(0), U'a');
    EXPECT_EQ(decodeSingleUtf8("\xC2\x80").value_or(0), 0x80u);
    EXPECT_EQ(decodeSingleUtf8("一").value_or(0), U'一');
    EXPECT_EQ(decodeSingleUtf8("\xEF\xBF\xBF").value_or(0), 0xFFFFu);
    EXPECT_EQ(decodeSingleUtf8("\xF4\x8F\xBF\xBF").value_or(0), 0x10FFFFu);
    for (const char* bad : {"\xC0\x80", "\xC1\xBF", "\xE0\x80\xAF", "\xE0\x9F\xBF",
                            "\xF0\x8F\xBF\xBF", "\xED\xA0\x80", "\xED\xBF\xBF", "\xF4\x90\x80\x80",
                            "\xF7\xBF\xBF\xBF", "\x80", "\xE4\xB8"}) {
        EXPECT_FALSE(decodeSingleUtf8(bad)) << ::testing::PrintToString(std::string(bad));
    }
    for (char32_t c : {U'a', char32_t{0x7FF}, char32_t{0xD7FF}, char32_t{0xE000}, U'永',
                       char32_t{0x10000}, char32_t{0x10FFFF}}) {
        EXPECT_EQ(decodeSingleUtf8(encodeUtf8(c)).value_or(0), c);
    }
}
