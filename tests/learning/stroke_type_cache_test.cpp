// SPDX-License-Identifier: Apache-2.0
// The stroke-type classifier kept between runs (learning/stroke_type_cache.h): trained once and
// loaded after, trained again when the cached one was made with other settings or is damaged,
// each time saying why.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "core/atomic_file.h"
#include "learning/stroke_type_cache.h"
#include "strokes/dataset_file.h"
#include "support/test_files.h"

using namespace calligraphy;
namespace fs = std::filesystem;

namespace {

StrokeTypeTrainingOptions tinyOptions() {
    StrokeTypeTrainingOptions options;
    options.perLabel = 12;
    options.fakes = 60;
    options.epochs = 1;
    return options;
}

bool mentions(const std::vector<std::string>& notes, const std::string& text) {
    for (const std::string& note : notes) {
        if (note.find(text) != std::string::npos) {
            return true;
        }
    }
    return false;
}

}  // namespace

TEST(StrokeTypeCache, TrainsOnceThenLoadsAndRetrainsWhenStaleOrDamaged) {
    const fs::path folder = calligraphy::testing::freshFolder("stroke-type-cache");
    std::vector<std::string> notes;
    const auto note = [&notes](const std::string& text) { notes.push_back(text); };

    StrokeTypeClassifier first =
        cachedStrokeTypeClassifier(folder, defaultDataset(), tinyOptions(), note);
    EXPECT_TRUE(mentions(notes, "training on every stroke type"));
    ASSERT_TRUE(fs::exists(strokeTypeClassifierPath(folder)));
    const std::vector<std::uint8_t> saved = readFileBytes(strokeTypeClassifierPath(folder));

    notes.clear();
    StrokeTypeClassifier loaded =
        cachedStrokeTypeClassifier(folder, defaultDataset(), tinyOptions(), note);
    EXPECT_TRUE(notes.empty());  // loaded, not trained
    EXPECT_EQ(encodeStrokeTypeClassifier(loaded), saved);

    notes.clear();
    StrokeTypeTrainingOptions other = tinyOptions();
    other.seed = 2;
    cachedStrokeTypeClassifier(folder, defaultDataset(), other, note);
    EXPECT_TRUE(mentions(notes, "other settings"));
    EXPECT_NE(readFileBytes(strokeTypeClassifierPath(folder)), saved);

    notes.clear();
    std::ofstream(strokeTypeClassifierPath(folder), std::ios::binary | std::ios::trunc) << "junk";
    StrokeTypeClassifier again = cachedStrokeTypeClassifier(folder, defaultDataset(), other, note);
    EXPECT_TRUE(mentions(notes, "training it again"));
    EXPECT_GT(again.labelCount(), 2);
    EXPECT_GT(readFileBytes(strokeTypeClassifierPath(folder)).size(), 4u);  // replaced
}
