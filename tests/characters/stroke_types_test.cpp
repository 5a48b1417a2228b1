// SPDX-License-Identifier: Apache-2.0
// The stroke-type table: every stroke of the dataset has a type, the nine classes keep their
// ids, compound names split by the median, and each type without a model is written by the
// class whose real medians fit its own best (the table's figures, recomputed).

#include <gtest/gtest.h>

#include <iostream>
#include <map>
#include <set>

#include "characters/procrustes.h"
#include "characters/stroke_types.h"
#include "core/random.h"
#include "strokes/dataset_file.h"

namespace calligraphy {
namespace {

TEST(StrokeTypes, NineClassesFirstWithTheirIds) {
    const auto& table = strokeTypeTable();
    for (const StrokeClassInfo& info : strokeClassTable()) {
        const StrokeTypeInfo& type = table[static_cast<std::size_t>(info.stroke)];
        EXPECT_EQ(type.id, info.id);
        EXPECT_EQ(type.hanzi, info.hanzi);
        EXPECT_TRUE(isPaperClass(type.stroke));
        EXPECT_EQ(type.writtenBy, info.stroke);
    }
    std::set<std::string_view> ids;
    for (const StrokeTypeInfo& type : table) {
        EXPECT_TRUE(ids.insert(type.id).second) << type.id;
        EXPECT_FALSE(type.hanzi.empty());
        EXPECT_FALSE(type.pinyin.empty());
        EXPECT_FALSE(type.english.empty());
        EXPECT_EQ(strokeTypeFromId(type.id), static_cast<std::size_t>(&type - table.data()));
    }
}

TEST(StrokeTypes, EveryStrokeOfTheDatasetHasOne) {
    const StrokeDataset& dataset = defaultDataset();
    std::map<std::string_view, std::size_t> counts;
    const auto& characters = dataset.characters();
    for (std::uint32_t c = 0; c < characters.size(); ++c) {
        for (std::uint16_t s = 0; s < characters[c].strokes.size(); ++s) {
            const std::size_t type = strokeTypeOf(dataset, {c, s});
            const StrokeTypeInfo& info = strokeTypeTable()[type];
            ++counts[info.id];
            const auto& stroke = characters[c].strokes[s];
            if (stroke.stroke) {
                EXPECT_EQ(type, static_cast<std::size_t>(*stroke.stroke));
            } else {
                EXPECT_FALSE(isPaperClass(info.stroke));
                const std::string& name = dataset.strokeNames()[stroke.nameIndex];
                EXPECT_EQ(info.cncharName, name) << characters[c].utf8() << " " << s;
            }
        }
    }
    // Every type of the table occurs, and the compound names were split.
    for (const StrokeTypeInfo& type : strokeTypeTable()) {
        EXPECT_GT(counts[type.id], 0u) << type.id;
    }
    EXPECT_EQ(counts["henggou"] + counts["hengpie"], 1918u);  // all of 横撇|横钩
    EXPECT_EQ(counts["xiegou"] + counts["wogou"], 329u);
    EXPECT_EQ(counts["hengzhezhezhegou"] + counts["hengpiewangou"], 194u);
}

TEST(StrokeTypes, CompoundNamesSplitWhereTheMedianSays) {
    const StrokeDataset& dataset = defaultDataset();
    const auto typeOf = [&](const char* character, std::uint16_t stroke) {
        const auto index = dataset.findCharacter(character);
        EXPECT_TRUE(index.has_value()) << character;
        return std::string(strokeTypeTable()[strokeTypeOf(dataset, {*index, stroke})].id);
    };
    EXPECT_EQ(typeOf("忍", 4), "wogou");   // 忍: 心's lying hook
    EXPECT_EQ(typeOf("戈", 1), "xiegou");  // 戈's slanting hook
    EXPECT_EQ(typeOf("乃", 0), "hengzhezhezhegou");
    EXPECT_EQ(typeOf("那", 4), "hengpiewangou");  // 阝
    EXPECT_EQ(typeOf("买", 0), "henggou");        // 乛 on top: flat
    EXPECT_EQ(typeOf("又", 0), "hengpie");
    EXPECT_EQ(typeOf("十", 1), "shu");
}

// The mean Procrustes residual of `from` medians fitted onto `to` medians (the table's measure).
double meanResidual(const std::vector<std::vector<PlanePoint>>& from,
                    const std::vector<std::vector<PlanePoint>>& to) {
    double sum = 0;
    for (const auto& a : from) {
        for (const auto& b : to) {
            sum += relativeResidual(a, b, fitSimilarity(a, b));
        }
    }
    return sum / static_cast<double>(from.size() * to.size());
}

TEST(StrokeTypes, NearestTypeFitsAlmostAsWellAsTheBestClass) {
    const StrokeDataset& dataset = defaultDataset();
    std::vector<std::vector<std::vector<PlanePoint>>> byType(strokeTypeTable().size());
    const auto& characters = dataset.characters();
    for (std::uint32_t c = 0; c < characters.size(); ++c) {
        if (characters[c].split != Split::Train) {
            continue;
        }
        for (std::uint16_t s = 0; s < characters[c].strokes.size(); ++s) {
            std::vector<PlanePoint> median;
            for (const Point2& p : characters[c].strokes[s].median) {
                median.push_back({p.x, p.y});
            }
            byType[strokeTypeOf(dataset, {c, s})].push_back(resampleByArcLength(median, 32));
        }
    }
    Random random(7);
    const auto pick = [&](const std::vector<std::vector<PlanePoint>>& all, std::size_t n) {
        std::vector<std::vector<PlanePoint>> chosen;
        for (std::size_t i = 0; i < std::min(n, all.size()); ++i) {
            chosen.push_back(all[random.below(all.size())]);
        }
        return chosen;
    };
    std::vector<std::vector<std::vector<PlanePoint>>> classSamples;
    for (std::size_t k = 0; k < kStrokeClassCount; ++k) {
        classSamples.push_back(pick(byType[k], 40));
    }
    for (std::size_t t = kStrokeClassCount; t < byType.size(); ++t) {
        const auto targets = pick(byType[t], 80);
        std::vector<double> residual;
        for (const auto& samples : classSamples) {
            residual.push_back(meanResidual(samples, targets));
        }
        const double best = *std::min_element(residual.begin(), residual.end());
        std::string ranking;
        for (std::size_t k = 0; k < residual.size(); ++k) {
            ranking +=
                " " + std::string(strokeClassTable()[k].id) + " " + std::to_string(residual[k]);
        }
        std::cout << strokeTypeTable()[t].id << ":" << ranking << "\n";
        const auto chosen = static_cast<std::size_t>(strokeTypeTable()[t].writtenBy);
        // Near ties (弯钩: changpie 0.239, hengzhegou 0.239) may swap with another sample.
        EXPECT_LE(residual[chosen], best * 1.12 + 0.01) << strokeTypeTable()[t].id;
    }
}

}  // namespace
}  // namespace calligraphy
