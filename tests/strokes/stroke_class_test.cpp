// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include "strokes/dataset_file.h"
#include "strokes/stroke_class.h"

using namespace calligraphy;

namespace {

// The classes of every stroke of a character of the shipped dataset, as ids ("-" = none).
std::vector<std::string> classesOf(const std::string& character) {
    const StrokeDataset& dataset = defaultDataset();
    const auto index = dataset.findCharacter(character);
    EXPECT_TRUE(index.has_value()) << character << " is not in the dataset";
    std::vector<std::string> ids;
    if (index) {
        for (const StrokeRecord& stroke : dataset.characters()[*index].strokes) {
            ids.push_back(stroke.stroke ? std::string(strokeClassInfo(*stroke.stroke).id) : "-");
        }
    }
    return ids;
}

Polyline verticalLine(float length) {
    return {{500, 600}, {500, 600 - length}};
}

}  // namespace

TEST(StrokeClass, TableHasNineClassesWithUniqueIdsInEnumOrder) {
    const auto& table = strokeClassTable();
    ASSERT_EQ(table.size(), 9u);
    for (std::size_t i = 0; i < table.size(); ++i) {
        EXPECT_EQ(static_cast<std::size_t>(table[i].stroke), i);
        EXPECT_EQ(strokeClassFromId(table[i].id), table[i].stroke);
        EXPECT_FALSE(table[i].hanzi.empty());
        EXPECT_FALSE(table[i].pinyin.empty());
        EXPECT_FALSE(table[i].english.empty());
    }
    EXPECT_FALSE(strokeClassFromId("Heng").has_value());
    EXPECT_FALSE(strokeClassFromId("").has_value());
}

TEST(StrokeClass, PieIsSplitByMedianLength) {
    EXPECT_EQ(classifyStroke("撇", verticalLine(249)), StrokeClass::DuanPie);
    EXPECT_EQ(classifyStroke("撇", verticalLine(250)), std::nullopt);
    EXPECT_EQ(classifyStroke("撇", verticalLine(450)), std::nullopt);
    EXPECT_EQ(classifyStroke("撇", verticalLine(451)), StrokeClass::ChangPie);
}

TEST(StrokeClass, HengPieNeedsVerticalExtent) {
    EXPECT_EQ(classifyStroke("横撇|横钩", verticalLine(250)), StrokeClass::HengPie);
    EXPECT_EQ(classifyStroke("横撇|横钩", verticalLine(249)), std::nullopt);
    // A long but flat 横钩 is not a 横撇.
    EXPECT_EQ(classifyStroke("横撇|横钩", Polyline{{100, 500}, {700, 500}, {650, 400}}),
              std::nullopt);
}

TEST(StrokeClass, NamesMapToClassesAndOthersToNone) {
    const Polyline any = verticalLine(300);
    EXPECT_EQ(classifyStroke("横", any), StrokeClass::Heng);
    EXPECT_EQ(classifyStroke("捺", any), StrokeClass::Na);
    EXPECT_EQ(classifyStroke("竖弯钩", any), StrokeClass::ShuWanGou);
    EXPECT_EQ(classifyStroke("横折钩", any), StrokeClass::HengZheGou);
    EXPECT_EQ(classifyStroke("竖折折钩", any), StrokeClass::ShuZheZheGou);
    EXPECT_EQ(classifyStroke("横斜钩", any), StrokeClass::HengXieGou);
    for (const char* other : {"点", "竖", "提", "横折", "竖钩", "横撇", "横钩", ""}) {
        EXPECT_EQ(classifyStroke(other, any), std::nullopt) << other;
    }
}

TEST(StrokeClass, KnownCharactersOfTheShippedDataset) {
    // 永: 点, 横折钩, 横撇|横钩 (spanning 313 units vertically), 撇 of medium length (between
    // 250 and 450 units, so in neither 撇 class), 捺.
    EXPECT_EQ(classesOf("永"), (std::vector<std::string>{"-", "hengzhegou", "hengpie", "-", "na"}));
    // 九: 撇 (long), 横斜钩.
    EXPECT_EQ(classesOf("九"), (std::vector<std::string>{"changpie", "hengxiegou"}));
    // 三: three 横.
    EXPECT_EQ(classesOf("三"), (std::vector<std::string>{"heng", "heng", "heng"}));
    // 七: 横, 竖弯钩.
    EXPECT_EQ(classesOf("七"), (std::vector<std::string>{"heng", "shuwangou"}));
}

TEST(StrokeClass, ShippedStrokesCarryTheClassTheRulesGive) {
    const StrokeDataset& dataset = defaultDataset();
    std::size_t checked = 0;
    for (const CharacterRecord& character : dataset.characters()) {
        for (const StrokeRecord& stroke : character.strokes) {
            ASSERT_EQ(stroke.stroke,
                      classifyStroke(dataset.strokeNames()[stroke.nameIndex], stroke.median))
                << character.utf8();
            ++checked;
        }
    }
    EXPECT_EQ(checked, dataset.strokeCount());
}

// Every stroke type: the nine classes first, then the others with ids of their own;
// a stroke in no class gets its type from its name, split by the median where it is compound.
TEST(StrokeType, TheTableExtendsTheNineClasses) {
    const auto& types = strokeTypeTable();
    ASSERT_EQ(types.size(), static_cast<std::size_t>(kStrokeTypeCount));
    for (std::size_t i = 0; i < types.size(); ++i) {
        EXPECT_EQ(static_cast<std::size_t>(types[i].stroke), i);
        EXPECT_EQ(strokeClassFromId(types[i].id), types[i].stroke) << types[i].id;
        EXPECT_EQ(isPaperClass(types[i].stroke), i < 9u);
        EXPECT_TRUE(isPaperClass(types[i].writtenBy)) << types[i].id;
        if (i < 9u) {
            EXPECT_EQ(types[i].id, strokeClassTable()[i].id);
            EXPECT_EQ(types[i].writtenBy, types[i].stroke);
        }
    }
}

TEST(StrokeType, NamesAndMediansGiveTheType) {
    const Polyline any = verticalLine(300);
    EXPECT_EQ(strokeTypeOfStroke("横", any), StrokeClass::Heng);  // a class is its own type
    EXPECT_EQ(strokeTypeOfStroke("撇", verticalLine(300)), StrokeClass::Pie);
    EXPECT_EQ(strokeTypeOfStroke("撇", verticalLine(500)), StrokeClass::ChangPie);
    EXPECT_EQ(strokeTypeOfStroke("横撇|横钩", verticalLine(100)), StrokeClass::HengGou);
    EXPECT_EQ(strokeTypeOfStroke("横撇|横钩", verticalLine(300)), StrokeClass::HengPie);
    EXPECT_EQ(strokeTypeOfStroke("斜钩|卧钩", verticalLine(400)), StrokeClass::XieGou);
    EXPECT_EQ(strokeTypeOfStroke("斜钩|卧钩", verticalLine(200)), StrokeClass::WoGou);
    const Polyline wide{{100, 500}, {500, 500}}, narrow{{100, 500}, {300, 500}};
    EXPECT_EQ(strokeTypeOfStroke("横折折折钩|横撇弯钩", wide), StrokeClass::HengZheZheZheGou);
    EXPECT_EQ(strokeTypeOfStroke("横折折折钩|横撇弯钩", narrow), StrokeClass::HengPieWanGou);
    EXPECT_EQ(strokeTypeOfStroke("竖", any), StrokeClass::Shu);
    EXPECT_EQ(strokeTypeOfStroke("点2", any), StrokeClass::ZuoDian);
    EXPECT_EQ(strokeTypeOfStroke("横折折|横折弯", any), StrokeClass::HengZheZhe);
    EXPECT_EQ(strokeTypeOfStroke("not a stroke", any), std::nullopt);
}

// The dataset indexes every stroke by its type, so a type's strokes are found as a class's are.
TEST(StrokeType, TheShippedDatasetIndexesEveryStrokeByType) {
    const StrokeDataset& dataset = defaultDataset();
    std::size_t indexed = 0;
    for (const StrokeClassInfo& info : strokeTypeTable()) {
        for (const Split split : {Split::Train, Split::Test}) {
            for (const StrokeRef& ref : dataset.strokesOf(info.stroke, split)) {
                ASSERT_EQ(dataset.stroke(ref).type, info.stroke);
                ++indexed;
            }
        }
    }
    EXPECT_EQ(indexed, dataset.strokeCount());
    EXPECT_GT(dataset.strokesOf(StrokeClass::Shu, Split::Train).size(), 10000u);
}
