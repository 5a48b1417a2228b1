// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "strokes/outline.h"

namespace calligraphy {

/// Every kind of stroke a character of the dataset needs. The first nine are the stroke classes
/// of the paper's §4.1 (Fig. 5, rows a–i), in the paper's order; the others are the
/// rest of the dataset's cnchar names, by frequency, a compound name ("横撇|横钩") split where
/// the median tells its parts apart. Any of them can be learned like a class; the values are a
/// public interface (file formats store them), so new ones only ever go at the end.
enum class StrokeClass : std::uint8_t {
    Heng = 0,          ///< (a) horizontal
    DuanPie,           ///< (b) short left-falling
    ChangPie,          ///< (c) long left-falling
    Na,                ///< (d) right-falling
    HengPie,           ///< (e) horizontal and left-falling
    ShuWanGou,         ///< (f) vertical and turn-right hook
    HengZheGou,        ///< (g) horizontal, fold and hook
    ShuZheZheGou,      ///< (h) vertical, fold and curved hook
    HengXieGou,        ///< (i) horizontal and curved hook
    Shu,               ///< 竖 vertical
    Pie,               ///< 撇 of 250–450 font units, between the short and the long class
    Dian,              ///< 点 dot
    HengZhe,           ///< 横折
    Ti,                ///< 提 rising
    HengGou,           ///< 横钩: the short part of 横撇|横钩
    ShuGou,            ///< 竖钩
    ZuoDian,           ///< 左点 (cnchar's 点2)
    PieZhe,            ///< 撇折
    ShuTi,             ///< 竖提
    ShuWan,            ///< 竖弯
    XieGou,            ///< 斜钩: the tall part of 斜钩|卧钩
    WoGou,             ///< 卧钩: the flat part
    PieDian,           ///< 撇点
    HengZheZheZheGou,  ///< 横折折折钩: the wide part of 横折折折钩|横撇弯钩
    HengPieWanGou,     ///< 横撇弯钩: the narrow part
    HengZheZhePie,     ///< 横折折撇
    HengZheTi,         ///< 横折提
    WanGou,            ///< 弯钩
    HengZheZhe,        ///< 横折折|横折弯, not split
    ShuZhePie,         ///< 竖折撇|竖折折, not split
    HengZheZheZhe,     ///< 横折折折
};

/// The paper's nine classes: the first values of StrokeClass.
inline constexpr int kStrokeClassCount = 9;
/// Every stroke type (docs/characters.md): the nine classes and the 22 others.
inline constexpr int kStrokeTypeCount = 31;

/// Whether a type is one of the paper's nine classes.
inline constexpr bool isPaperClass(StrokeClass stroke) {
    return static_cast<int>(stroke) < kStrokeClassCount;
}

/// Everything the studio shows about a class or type. `id` is a public interface (file names,
/// the batch command line); the other fields are for people.
struct StrokeClassInfo {
    StrokeClass stroke;
    std::string_view id;          ///< e.g. "hengzhegou"
    std::string_view hanzi;       ///< e.g. "横折钩"
    std::string_view pinyin;      ///< e.g. "héng zhé gōu"
    std::string_view english;     ///< the paper's name, e.g. "horizontal, fold and hook"
    std::string_view cncharName;  ///< the stroke name cnchar-order gives, e.g. "横折钩"
    /// The class of the nine whose model writes the type where no model of its own was learned:
    /// the one whose real medians fit the type's best under a similarity transform (itself for
    /// the nine; stroke_class.cpp gives the figures).
    StrokeClass writtenBy;
    std::string_view rule;  ///< how the median picks it out of its cnchar name, for people
};

/// The nine classes, indexed by the enum's value.
const std::array<StrokeClassInfo, kStrokeClassCount>& strokeClassTable();
/// Every type, indexed by the enum's value: the nine classes first.
const std::array<StrokeClassInfo, kStrokeTypeCount>& strokeTypeTable();

const StrokeClassInfo& strokeClassInfo(StrokeClass stroke);

/// The class's id as a string ("hengzhegou"): file names, messages.
std::string strokeClassId(StrokeClass stroke);

/// The class or type with this id, if any ("heng", "duanpie", …, "shu", …).
std::optional<StrokeClass> strokeClassFromId(std::string_view id);

/// The type of a stroke, from its cnchar name and its median in font units: its class by the
/// class rules below when it has one; otherwise its name, split by the median's extent where
/// the name is compound (横撇|横钩 under 250 units tall is 横钩; 斜钩|卧钩 from 330 units tall is
/// 斜钩; 横折折折钩|横撇弯钩 from 260 units wide is 横折折折钩), and a 撇 of 250–450 units is Pie.
/// nullopt for a name the table does not know (a dataset built from other packages).
std::optional<StrokeClass> strokeTypeOfStroke(std::string_view cncharName, const Polyline& median);

/// The class rules (docs/dataset.md, "How a stroke is classified"), on a stroke's cnchar name and
/// its median polyline in font units: 撇 is short (length < 250) or long (length > 450) and
/// otherwise in no class; 横撇|横钩 counts as 横撇 only when the median spans at least 250 units
/// vertically. Returns no class for every other stroke (点, 竖, …): those are types
/// (strokeTypeOfStroke).
std::optional<StrokeClass> classifyStroke(std::string_view cncharName, const Polyline& median);

}  // namespace calligraphy
