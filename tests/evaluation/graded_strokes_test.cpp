// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <map>

#include "evaluation/graded_strokes.h"
#include "strokes/dataset_file.h"

using namespace calligraphy;

TEST(GradedStrokes, ThreeGradesOfEqualSizeFromTheTestSplitOnly) {
    const StrokeDataset& dataset = defaultDataset();
    const std::vector<GradedStroke> graded = makeGradedStrokes(dataset, StrokeClass::HengXieGou);
    std::map<Grade, int> counts;
    std::map<std::string, int> kinds;
    for (const GradedStroke& stroke : graded) {
        ++counts[stroke.grade];
        ++kinds[stroke.kind];
        EXPECT_EQ(stroke.image.width, 28);
        EXPECT_EQ(stroke.image.height, 28);
        if (stroke.kind == "blob" || stroke.kind == "scribble") {
            continue;
        }
        EXPECT_EQ(dataset.character(stroke.source).split, Split::Test)
            << "graded strokes must be unseen";
        const auto cls = dataset.stroke(stroke.source).stroke;
        if (stroke.kind == "other-class") {
            EXPECT_NE(cls, StrokeClass::HengXieGou);
        } else {
            EXPECT_EQ(cls, StrokeClass::HengXieGou);
        }
    }
    EXPECT_EQ(counts[Grade::Good], 29);  // every real test stroke of the class
    EXPECT_EQ(counts[Grade::Acceptable], 29);
    EXPECT_EQ(counts[Grade::Poor], 29);
    for (const char* kind : {"real", "warp", "thickness", "bend", "strong-warp", "truncated",
                             "broken", "blob", "scribble", "other-class"}) {
        EXPECT_GT(kinds[kind], 0) << kind;
    }
}

TEST(GradedStrokes, AreDeterministicForASeed) {
    const StrokeDataset& dataset = defaultDataset();
    const auto a = makeGradedStrokes(dataset, StrokeClass::Na, 5);
    const auto b = makeGradedStrokes(dataset, StrokeClass::Na, 5);
    const auto c = makeGradedStrokes(dataset, StrokeClass::Na, 6);
    ASSERT_EQ(a.size(), b.size());
    bool anyDifferent = false;
    for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(a[i].image.pixels, b[i].image.pixels) << i;
        anyDifferent = anyDifferent || a[i].image.pixels != c[i].image.pixels;
    }
    EXPECT_TRUE(anyDifferent);
}

TEST(GradedStrokes, DistortionsChangeTheStrokeMoreForPoorThanForAcceptable) {
    const StrokeDataset& dataset = defaultDataset();
    const auto graded = makeGradedStrokes(dataset, StrokeClass::Heng);
    const std::size_t n = graded.size() / 3;
    auto difference = [](const GrayImage& x, const GrayImage& y) {
        double sum = 0;
        for (std::size_t i = 0; i < x.pixels.size(); ++i) {
            sum += std::abs(x.pixels[i] - y.pixels[i]);
        }
        return sum;
    };
    double acceptable = 0, poorWarp = 0;
    int warps = 0;
    for (std::size_t i = 0; i < n; ++i) {
        acceptable += difference(graded[i].image, graded[n + i].image);
        if (graded[2 * n + i].kind == "strong-warp") {
            poorWarp += difference(graded[i].image, graded[2 * n + i].image);
            ++warps;
        }
    }
    EXPECT_GT(poorWarp / warps, 1.3 * acceptable / static_cast<double>(n));
}
