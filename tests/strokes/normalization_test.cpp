// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/errors.h"
#include "core/random.h"
#include "io/image_file.h"
#include "strokes/dataset_file.h"
#include "strokes/image_import.h"
#include "strokes/stroke_rendering.h"
#include "support/test_files.h"

using namespace calligraphy;

namespace {

const OutlinePath& strokeOf(const std::string& character, std::size_t index) {
    const StrokeDataset& dataset = defaultDataset();
    return dataset.characters()[dataset.findCharacter(character).value()].strokes[index].outline;
}

double meanAbsoluteDifference(const GrayImage& a, const GrayImage& b) {
    EXPECT_EQ(a.width, b.width);
    EXPECT_EQ(a.height, b.height);
    double sum = 0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) {
        sum += std::abs(a.pixels[i] - b.pixels[i]);
    }
    return sum / static_cast<double>(a.pixels.size());
}

// Ink bounds of a normalised image: (width, height) of the pixels above 0.1.
std::pair<int, int> inkExtent(const GrayImage& image) {
    int minX = image.width, maxX = -1, minY = image.height, maxY = -1;
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            if (image.at(x, y) > 0.1f) {
                minX = std::min(minX, x), maxX = std::max(maxX, x);
                minY = std::min(minY, y), maxY = std::max(maxY, y);
            }
        }
    }
    return {maxX - minX + 1, maxY - minY + 1};
}

// A white-on-black picture of a stroke with a wide border, as a scan would have.
GrayImage pictureOf(const OutlinePath& outline, int resolution) {
    const GrayImage canvas = rasterizeOutlines(flattenOutline(outline), resolution);
    const int border = resolution / 3;
    GrayImage picture(canvas.width + 2 * border, canvas.height + 2 * border, 0.0f);
    for (int y = 0; y < canvas.height; ++y) {
        for (int x = 0; x < canvas.width; ++x) {
            picture.at(x + border, y + border) = canvas.at(x, y);
        }
    }
    return picture;
}

GrayImage inverted(GrayImage image) {
    for (float& value : image.pixels) {
        value = 1.0f - value;
    }
    return image;
}

std::string importError(const std::filesystem::path& path) {
    try {
        importStrokeImage(path);
    } catch (const InputError& error) {
        return error.what();
    }
    return "";
}

}  // namespace

TEST(Normalization, ScaledToTheLongerSideAndCentred) {
    const GrayImage image = renderStrokeImage(strokeOf("三", 2));  // a long, flat 横
    ASSERT_EQ(image.width, 28);
    ASSERT_EQ(image.height, 28);
    const auto [width, height] = inkExtent(image);
    EXPECT_EQ(width, 24);
    EXPECT_LT(height, 12);
    // Centred: the first and last ink columns are the 2-pixel margin from the edges.
    EXPECT_GT(image.at(2, 14) + image.at(2, 13) + image.at(2, 12) + image.at(2, 15), 0.0f);
    for (int y = 0; y < 28; ++y) {
        EXPECT_EQ(image.at(0, y), 0.0f);
        EXPECT_EQ(image.at(27, y), 0.0f);
    }
}

TEST(Normalization, SameStrokeAtAnotherSizeGivesTheSameImage) {
    for (const auto& [character, index] : {std::pair{"永", 1}, {"九", 1}, {"三", 0}, {"人", 1}}) {
        const OutlinePath& outline = strokeOf(character, static_cast<std::size_t>(index));
        const GrayImage small = importStrokePicture(pictureOf(outline, 150));
        const GrayImage large = importStrokePicture(pictureOf(outline, 700));
        EXPECT_LT(meanAbsoluteDifference(small, large), 0.03) << character;
        EXPECT_LT(meanAbsoluteDifference(large, renderStrokeImage(outline)), 0.03) << character;
    }
}

TEST(Normalization, InvertedPictureGivesTheSameImage) {
    const OutlinePath& outline = strokeOf("永", 4);
    const GrayImage whiteOnBlack = importStrokePicture(pictureOf(outline, 300));
    const GrayImage blackOnWhite = importStrokePicture(inverted(pictureOf(outline, 300)));
    EXPECT_LT(meanAbsoluteDifference(whiteOnBlack, blackOnWhite), 0.01);
}

TEST(Normalization, PhotoOfInkOnPaperIsCleanedUp) {
    // Dark ink (0.15) on uneven light paper (0.75–0.9) with sensor noise and a fly speck.
    const OutlinePath& outline = strokeOf("永", 4);
    const GrayImage clean = importStrokePicture(pictureOf(outline, 300));
    GrayImage photo = pictureOf(outline, 300);
    Random random(5);
    for (int y = 0; y < photo.height; ++y) {
        for (int x = 0; x < photo.width; ++x) {
            const float paper =
                0.75f + 0.15f * static_cast<float>(x) / static_cast<float>(photo.width);
            const float ink = photo.at(x, y);
            photo.at(x, y) =
                paper * (1 - ink) + 0.15f * ink + static_cast<float>(random.uniform(-0.03, 0.03));
        }
    }
    for (int y = 10; y < 13; ++y) {
        for (int x = 10; x < 13; ++x) {
            photo.at(x, y) = 0.1f;
        }
    }
    EXPECT_LT(meanAbsoluteDifference(importStrokePicture(photo), clean), 0.04);
}

TEST(Normalization, BlankPicturesAreClearErrors) {
    for (const float level : {0.0f, 1.0f, 0.5f}) {
        try {
            importStrokePicture(GrayImage(64, 48, level));
            FAIL() << level;
        } catch (const InputError& error) {
            EXPECT_NE(std::string(error.what()).find("no ink"), std::string::npos) << error.what();
        }
    }
    EXPECT_THROW(normalizeInkImage(GrayImage(28, 28, 0.0f)), InputError);
    EXPECT_THROW(importStrokePicture(GrayImage()), InputError);
}

TEST(ImageImport, FilesThatAreNotImagesAreNamed) {
    const auto folder = calligraphy::testing::freshFolder("image-import");
    const auto text = folder / "notes.png";
    std::ofstream(text) << "this is not a picture";
    const auto empty = folder / "empty.jpg";
    std::ofstream{empty};
    EXPECT_NE(importError(text).find("notes.png: is not an image"), std::string::npos)
        << importError(text);
    EXPECT_NE(importError(empty).find("empty.jpg: is empty"), std::string::npos)
        << importError(empty);
    EXPECT_NE(importError(folder / "missing.png").find("no such file"), std::string::npos);
    EXPECT_NE(importError(folder).find("not a regular file"), std::string::npos);

    // A real PNG of a blank page is an image, but has no stroke.
    writePngFile(GrayImage(40, 40, 1.0f), folder / "blank.png");
    EXPECT_NE(importError(folder / "blank.png").find("no ink"), std::string::npos);

    // And a PNG of a stroke round-trips through the file.
    const GrayImage stroke = renderStrokeImage(strokeOf("九", 1));
    writePngFile(inverted(stroke), folder / "stroke.png");
    EXPECT_LT(meanAbsoluteDifference(importStrokeImage(folder / "stroke.png"), stroke), 0.03);
    std::filesystem::remove_all(folder);
}
