// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>

#include "core/atomic_file.h"
#include "core/errors.h"
#include "evaluation/model_file.h"
#include "support/test_files.h"

using namespace calligraphy;
using calligraphy::testing::contains;

namespace {

std::vector<GrayImage> someImages() {
    std::vector<GrayImage> images;
    for (int i = 0; i < 5; ++i) {
        GrayImage image(28, 28, 0.0f);
        for (int x = 3; x < 25; ++x) {
            image.at(x, 10 + i) = 1.0f;
        }
        images.push_back(image);
    }
    return images;
}

StrokeEvaluator trainedLookingEvaluator() {
    StrokeEvaluator evaluator(StrokeClass::HengZheGou);
    evaluator.autoEncoder().initialize(11);
    evaluator.training().seed = 11;
    evaluator.training().epochsRun = 2;
    evaluator.training().bestEpoch = 2;
    evaluator.training().history = {{1, 0.5, 0.6, 1.0}, {2, 0.4, 0.45, 1.1}};
    return evaluator;
}

std::string decodeError(const std::vector<std::uint8_t>& bytes) {
    return calligraphy::testing::errorMessage<InputError>(
        [&] { decodeEvaluator(bytes, "heng.cae"); });
}

}  // namespace

TEST(ModelFile, SaveThenLoadGivesIdenticalScores) {
    StrokeEvaluator original = trainedLookingEvaluator();
    const auto path = calligraphy::testing::freshFolder("model-file") / "hengzhegou.cae";
    saveEvaluator(original, path);
    StrokeEvaluator loaded = loadEvaluator(path);
    EXPECT_EQ(loaded.strokeClass(), StrokeClass::HengZheGou);
    EXPECT_EQ(loaded.score(someImages()), original.score(someImages()));
    EXPECT_EQ(loaded.training().history.size(), 2u);
    EXPECT_DOUBLE_EQ(loaded.training().history[1].validationLoss, 0.45);
    EXPECT_EQ(encodeEvaluator(loaded), encodeEvaluator(original));
    std::filesystem::remove_all(path.parent_path());
}

TEST(ModelFile, TruncatedFileIsAClearError) {
    StrokeEvaluator evaluator = trainedLookingEvaluator();
    const std::vector<std::uint8_t> bytes = encodeEvaluator(evaluator);
    for (const std::size_t size :
         {std::size_t{0}, std::size_t{10}, bytes.size() / 3, bytes.size() - 4}) {
        const std::string error =
            decodeError({bytes.begin(), bytes.begin() + static_cast<long>(size)});
        EXPECT_TRUE(contains(error, "truncated") || contains(error, "bad magic"))
            << size << ": " << error;
    }
}

TEST(ModelFile, BadChecksumVersionAndMagicAreNamed) {
    StrokeEvaluator evaluator = trainedLookingEvaluator();
    const std::vector<std::uint8_t> bytes = encodeEvaluator(evaluator);
    std::vector<std::uint8_t> flipped = bytes;
    flipped[bytes.size() - 100] ^= 1;
    EXPECT_TRUE(contains(decodeError(flipped), "checksum mismatch")) << decodeError(flipped);
    std::vector<std::uint8_t> future = bytes;
    future[8] = 9;
    EXPECT_TRUE(contains(decodeError(future), "format version 9 is not supported"))
        << decodeError(future);
    std::vector<std::uint8_t> other = bytes;
    other[0] = 'X';
    EXPECT_TRUE(contains(decodeError(other), "bad magic"));
}

TEST(ModelFile, OtherArchitectureIsRejectedEvenWithAValidChecksum) {
    StrokeEvaluator evaluator = trainedLookingEvaluator();
    std::vector<std::uint8_t> bytes = encodeEvaluator(evaluator);
    // "conv2d 1->32 k4 s2 p1" becomes "conv2d 1->32 k5 s2 p1".
    const std::string needle = "conv2d 1->32 k4";
    const auto at = std::search(bytes.begin(), bytes.end(), needle.begin(), needle.end());
    ASSERT_NE(at, bytes.end());
    *(at + static_cast<long>(needle.size()) - 1) = '5';
    calligraphy::testing::resealChecksum(bytes);
    const std::string error = decodeError(bytes);
    EXPECT_TRUE(contains(error, "of another architecture")) << error;
    EXPECT_TRUE(contains(error, "conv2d 1->32 k5")) << error;
}

TEST(ModelFile, NonFiniteWeightIsRejected) {
    StrokeEvaluator evaluator = trainedLookingEvaluator();
    std::vector<std::uint8_t> bytes = encodeEvaluator(evaluator);
    const float nan = std::nanf("");
    std::memcpy(bytes.data() + bytes.size() - 4, &nan, sizeof nan);  // the last bias
    calligraphy::testing::resealChecksum(bytes);
    EXPECT_TRUE(contains(decodeError(bytes), "non-finite weight")) << decodeError(bytes);
}

TEST(ModelFile, MissingFileIsNamed) {
    try {
        loadEvaluator("/nonexistent/models/heng.cae");
        FAIL();
    } catch (const InputError& error) {
        EXPECT_TRUE(contains(error.what(), "/nonexistent/models/heng.cae: no such file"))
            << error.what();
    }
}
