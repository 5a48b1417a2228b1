// SPDX-License-Identifier: Apache-2.0
// The evaluator cache key: equal for the same data and settings, different when either changes,
// and a cache hit gives back the very model that was stored.

#include <gtest/gtest.h>

#include <filesystem>

#include "core/atomic_file.h"
#include "evaluation/model_file.h"
#include "pipeline/evaluator_cache.h"
#include "support/test_files.h"

using namespace calligraphy;

TEST(EvaluatorCacheKey, DependsOnTheDatasetBytesAndEveryTrainingSetting) {
    const DatasetIdentity embedded = identifyDataset("embedded");
    EXPECT_GT(embedded.size, 1000000u);
    const TrainingOptions options;
    const EvaluatorCacheKey key = evaluatorCacheKey(embedded, options);
    EXPECT_EQ(key.hash.size(), 16u);
    EXPECT_EQ(evaluatorCacheKey(identifyDataset("embedded"), options).hash, key.hash);

    // The same bytes through a file give the same key; one changed byte another.
    const std::filesystem::path folder = calligraphy::testing::freshFolder("evaluator-cache-key");
    const std::filesystem::path copy = folder / "copy.csds";
    std::filesystem::copy_file(
        std::string(CALLIGRAPHY_SOURCE_DIR) + "/resources/dataset/strokes.csds", copy);
    EXPECT_EQ(evaluatorCacheKey(identifyDataset(copy.string()), options).hash, key.hash);
    std::vector<std::uint8_t> bytes = readFileBytes(copy);
    bytes[bytes.size() / 2] ^= 1;
    writeFileAtomically(copy, bytes);
    EXPECT_NE(evaluatorCacheKey(identifyDataset(copy.string()), options).hash, key.hash);

    auto changed = [&](auto change) {
        TrainingOptions other = options;
        change(other);
        return evaluatorCacheKey(embedded, other).hash != key.hash;
    };
    EXPECT_TRUE(changed([](TrainingOptions& o) { o.maxEpochs += 1; }));
    EXPECT_TRUE(changed([](TrainingOptions& o) { o.batchSize += 1; }));
    EXPECT_TRUE(changed([](TrainingOptions& o) { o.patience += 1; }));
    EXPECT_TRUE(changed([](TrainingOptions& o) { o.learningRate *= 2; }));
    EXPECT_TRUE(changed([](TrainingOptions& o) { o.validationFraction = 0.2; }));
    EXPECT_TRUE(changed([](TrainingOptions& o) { o.seed += 1; }));
    EXPECT_TRUE(calligraphy::testing::contains(key.description, "epochs=40"));
}

TEST(EvaluatorCache, StoresAndFindsAModelAndTreatsADamagedOneAsAbsent) {
    const std::filesystem::path root = calligraphy::testing::freshFolder("evaluator-cache");
    const EvaluatorCache cache(root, evaluatorCacheKey(identifyDataset("embedded"), {}));
    EXPECT_FALSE(cache.find(StrokeClass::Na));
    StrokeEvaluator evaluator(StrokeClass::Na);
    evaluator.autoEncoder().initialize(7);
    cache.store(evaluator);
    EXPECT_TRUE(std::filesystem::exists(cache.folder() / "key.txt"));
    EXPECT_EQ(cache.modelPath(StrokeClass::Na), cache.folder() / "na.cae");
    auto found = cache.find(StrokeClass::Na);
    ASSERT_TRUE(found);
    EXPECT_EQ(encodeEvaluator(*found), encodeEvaluator(evaluator));
    std::vector<std::uint8_t> bytes = readFileBytes(cache.modelPath(StrokeClass::Na));
    bytes.resize(bytes.size() / 2);
    writeFileAtomically(cache.modelPath(StrokeClass::Na), bytes);
    EXPECT_FALSE(cache.find(StrokeClass::Na));
}
