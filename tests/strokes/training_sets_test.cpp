// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <array>
#include <set>
#include <sstream>

#include "core/errors.h"
#include "strokes/dataset_builder.h"
#include "strokes/dataset_file.h"
#include "strokes/training_sets.h"

using namespace calligraphy;

namespace {

bool sameSpecs(const std::vector<SampleSpec>& a, const std::vector<SampleSpec>& b) {
    if (a.size() != b.size()) {
        return false;
    }
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (!(a[i].source == b[i].source) ||
            a[i].augmentation.has_value() != b[i].augmentation.has_value()) {
            return false;
        }
        if (a[i].augmentation &&
            (a[i].augmentation->rotationDegrees != b[i].augmentation->rotationDegrees ||
             a[i].augmentation->thickness != b[i].augmentation->thickness)) {
            return false;
        }
    }
    return true;
}

}  // namespace

TEST(Split, IsByCharacterAndDisjoint) {
    const StrokeDataset& dataset = defaultDataset();
    std::size_t test = 0;
    for (const CharacterRecord& character : dataset.characters()) {
        EXPECT_EQ(character.split, splitOfCharacter(character.codepoint));
        test += character.split == Split::Test;
    }
    // About 20 % of the characters are test characters.
    const double fraction =
        static_cast<double>(test) / static_cast<double>(dataset.characters().size());
    EXPECT_GT(fraction, 0.18);
    EXPECT_LT(fraction, 0.22);
    for (const StrokeClassInfo& info : strokeClassTable()) {
        const ClassSelection selection = selectClassSamples(dataset, info.stroke);
        std::set<std::uint32_t> trainCharacters, testCharacters;
        for (const SampleSpec& sample : selection.train) {
            trainCharacters.insert(sample.source.character);
            EXPECT_EQ(dataset.character(sample.source).split, Split::Train);
            EXPECT_EQ(dataset.stroke(sample.source).stroke, info.stroke);
        }
        for (const SampleSpec& sample : selection.test) {
            testCharacters.insert(sample.source.character);
            EXPECT_EQ(dataset.character(sample.source).split, Split::Test);
            EXPECT_FALSE(sample.augmentation.has_value()) << "test strokes are never augmented";
        }
        for (const std::uint32_t character : testCharacters) {
            EXPECT_EQ(trainCharacters.count(character), 0u) << info.id;
        }
    }
}

TEST(TrainingSets, EveryClassHasThePapersFiveHundredImages) {
    const StrokeDataset& dataset = defaultDataset();
    for (const StrokeClassInfo& info : strokeClassTable()) {
        const ClassSelection selection = selectClassSamples(dataset, info.stroke);
        EXPECT_EQ(selection.train.size(), 500u) << info.id;
        EXPECT_EQ(selection.test.size(), std::min<std::size_t>(100, selection.availableTest))
            << info.id;
        // Real strokes are used first; augmentation only makes up what is missing.
        EXPECT_EQ(selection.realTrainCount(), std::min<std::size_t>(500, selection.availableTrain));
        EXPECT_EQ(selection.augmentedTrainCount(), 500 - selection.realTrainCount());
        std::set<std::pair<std::uint32_t, std::uint16_t>> real;
        for (const SampleSpec& sample : selection.train) {
            if (!sample.augmentation) {
                EXPECT_TRUE(real.insert({sample.source.character, sample.source.stroke}).second)
                    << "a real stroke is used twice in " << info.id;
            }
        }
    }
    EXPECT_GT(selectClassSamples(dataset, StrokeClass::HengXieGou).augmentedTrainCount(), 300u);
    EXPECT_EQ(selectClassSamples(dataset, StrokeClass::Heng).augmentedTrainCount(), 0u);
}

// The nine classes' training and test sets, sample by sample (source character, stroke and
// augmentation, as `dataset export` writes them to index.csv), pinned by an FNV-1a hash: the
// evaluators of the presets learn from exactly these. Adding the characters without a stroke of
// the nine (心, 出) left all of them as they were — the split is by code point and those
// characters add nothing to the nine classes' pools. A change here changes every preset's
// learning results: make it deliberately and say so.
TEST(TrainingSets, TheNineClassesSetsAreUnchangedSampleForSample) {
    const StrokeDataset& dataset = defaultDataset();
    const std::array<std::uint64_t, kStrokeClassCount> expected{
        0x47aa036bdd5d383cull,  // heng
        0x659310525a905859ull,  // duanpie
        0x1cfb7de2abc8b982ull,  // changpie
        0xf95d89d5b73ea72bull,  // na
        0xcc54dd81d6f655c2ull,  // hengpie
        0xb799bea530fa339full,  // shuwangou
        0x3d8ff03b59ecfa9eull,  // hengzhegou
        0x110d73b2d179e377ull,  // shuzhezhegou
        0x2b4b65a1232c50f4ull,  // hengxiegou
    };
    for (const StrokeClassInfo& info : strokeClassTable()) {
        const ClassSelection selection = selectClassSamples(dataset, info.stroke);
        std::ostringstream lines;
        for (const Split split : {Split::Train, Split::Test}) {
            for (const SampleSpec& sample :
                 split == Split::Train ? selection.train : selection.test) {
                const Augmentation a = sample.augmentation.value_or(Augmentation{});
                lines << splitName(split) << "," << dataset.character(sample.source).utf8() << ","
                      << sample.source.stroke << "," << (sample.augmentation ? 1 : 0) << ","
                      << a.rotationDegrees << "," << a.scaleX << "," << a.scaleY << "," << a.shear
                      << "," << a.thickness << "\n";
            }
        }
        std::uint64_t hash = 0xcbf29ce484222325ull;
        for (const char c : lines.str()) {
            hash = (hash ^ static_cast<unsigned char>(c)) * 0x100000001b3ull;
        }
        EXPECT_EQ(hash, expected[static_cast<std::size_t>(info.stroke)]) << info.id;
    }
}

TEST(TrainingSets, AugmentationIsDeterministicForASeed) {
    const StrokeDataset& dataset = defaultDataset();
    const ClassSelection a = selectClassSamples(dataset, StrokeClass::ShuZheZheGou);
    const ClassSelection b = selectClassSamples(dataset, StrokeClass::ShuZheZheGou);
    EXPECT_TRUE(sameSpecs(a.train, b.train));
    SelectionOptions other;
    other.seed = 7;
    const ClassSelection c = selectClassSamples(dataset, StrokeClass::ShuZheZheGou, other);
    EXPECT_FALSE(sameSpecs(a.train, c.train));

    // The same specs render the same pixels, whatever the thread count.
    const std::vector<SampleSpec> augmented(a.train.end() - 40, a.train.end());
    ASSERT_TRUE(augmented.front().augmentation.has_value());
    const std::vector<GrayImage> first = renderSamples(dataset, augmented);
    setenv("CALLIGRAPHY_THREADS", "1", 1);
    const std::vector<GrayImage> second = renderSamples(dataset, augmented);
    unsetenv("CALLIGRAPHY_THREADS");
    ASSERT_EQ(first.size(), second.size());
    for (std::size_t i = 0; i < first.size(); ++i) {
        EXPECT_EQ(first[i].pixels, second[i].pixels) << i;
    }
}

TEST(TrainingSets, AugmentedImageDiffersFromItsSourceButStaysClose) {
    const StrokeDataset& dataset = defaultDataset();
    const ClassSelection selection = selectClassSamples(dataset, StrokeClass::HengXieGou);
    const SampleSpec& augmented = selection.train.back();
    ASSERT_TRUE(augmented.augmentation.has_value());
    const GrayImage changed = renderSample(dataset, augmented);
    const GrayImage original = renderSample(dataset, {augmented.source, std::nullopt});
    double difference = 0, ink = 0;
    for (std::size_t i = 0; i < changed.pixels.size(); ++i) {
        difference += std::abs(changed.pixels[i] - original.pixels[i]);
        ink += original.pixels[i];
    }
    EXPECT_GT(difference, 0.05 * ink) << "augmentation changed nothing";
    EXPECT_LT(difference, 1.5 * ink) << "augmentation destroyed the stroke";
}

// A stroke type is learned from its real strokes like a class: 竖 has thousands,
// 横钩 (the short part of 横撇|横钩) hundreds; one too rare to learn from is refused with what
// stands in for it.
TEST(TrainingSets, TypesBeyondTheNineHaveSetsAndTheRareOnesAreRefused) {
    const StrokeDataset& dataset = defaultDataset();
    for (const StrokeClass type : {StrokeClass::Shu, StrokeClass::HengGou, StrokeClass::WoGou}) {
        const ClassSelection selection = selectClassSamples(dataset, type);
        EXPECT_EQ(selection.train.size(), 500u) << strokeClassId(type);
        EXPECT_GT(selection.test.size(), 0u) << strokeClassId(type);
        for (const SampleSpec& sample : selection.train) {
            ASSERT_EQ(dataset.stroke(sample.source).type, type);
            ASSERT_EQ(dataset.character(sample.source).split, Split::Train);
        }
    }
    EXPECT_TRUE(isLearnable(dataset, StrokeClass::Shu));
    EXPECT_FALSE(isLearnable(dataset, StrokeClass::HengZheZheZhe));
    try {
        selectClassSamples(dataset, StrokeClass::HengZheZheZhe);
        ADD_FAILURE() << "a type with one stroke in all was learned from";
    } catch (const InputError& error) {
        const std::string message = error.what();
        EXPECT_NE(message.find("hengzhezhezhe (横折折折)"), std::string::npos) << message;
        EXPECT_NE(message.find("changpie's model"), std::string::npos) << message;
    }
    const std::vector<StrokeClass> learnable = learnableStrokeTypes(dataset);
    ASSERT_GE(learnable.size(), 9u);
    for (std::size_t i = 0; i < 9; ++i) {
        EXPECT_EQ(learnable[i], strokeClassTable()[i].stroke);  // the nine classes first
    }
}
