// SPDX-License-Identifier: Apache-2.0
#include "strokes/stroke_class.h"

namespace calligraphy {

namespace {

using C = StrokeClass;

// writtenBy for the types beyond the nine: the class with the least mean Procrustes residual
// (similarity fit of 40 real training medians of the class onto 80 of the type, 32 points by arc
// length, residual RMS over the type median's RMS radius; characters_stroke_types_test computes
// and prints it). Measured on the shipped dataset (best, runner-up): 竖 heng 0.093, changpie
// 0.114; 撇 (250–450) changpie 0.091, heng 0.122; 点 heng 0.078, changpie 0.105; 横折
// hengzhegou 0.320, changpie 0.390; 提 heng 0.094, na 0.132; 横钩 hengzhegou 0.397, changpie
// 0.404; 竖钩 changpie 0.206, heng 0.249; 点2 heng 0.092, changpie 0.128; 撇折 shuwangou 0.364,
// hengxiegou 0.495; 竖提 shuwangou 0.340, na 0.393; 竖弯 shuwangou 0.320, na 0.339; 斜钩 na
// 0.256, shuwangou 0.319; 卧钩 shuwangou 0.201, na 0.382; 撇点 na 0.192, heng 0.303; 横折折折钩
// changpie 0.387, hengzhegou 0.418; 横撇弯钩 changpie 0.305, duanpie 0.329; 横折折撇 hengpie
// 0.289, changpie 0.331; 横折提 hengxiegou 0.386, duanpie 0.427; 弯钩 changpie 0.236,
// hengzhegou 0.299; 横折折|横折弯 na 0.319, hengxiegou 0.335; 竖折撇|竖折折 na 0.321, heng 0.329;
// 横折折折 (one stroke) changpie 0.235, duanpie 0.251. A residual of 0.3 or more means that no
// class has the type's folds: its strokes come out as the nearest class's shape.
constexpr std::array<StrokeClassInfo, kStrokeTypeCount> kTypes{{
    {C::Heng, "heng", "横", "héng", "horizontal", "横", C::Heng, "class rule"},
    {C::DuanPie, "duanpie", "短撇", "duǎn piě", "short left-falling", "撇", C::DuanPie,
     "class rule: length < 250"},
    {C::ChangPie, "changpie", "长撇", "cháng piě", "long left-falling", "撇", C::ChangPie,
     "class rule: length > 450"},
    {C::Na, "na", "捺", "nà", "right-falling", "捺", C::Na, "class rule"},
    {C::HengPie, "hengpie", "横撇", "héng piě", "horizontal and left-falling", "横撇|横钩",
     C::HengPie, "class rule: vertical extent ≥ 250"},
    {C::ShuWanGou, "shuwangou", "竖弯钩", "shù wān gōu", "vertical and turn-right hook", "竖弯钩",
     C::ShuWanGou, "class rule"},
    {C::HengZheGou, "hengzhegou", "横折钩", "héng zhé gōu", "horizontal, fold and hook", "横折钩",
     C::HengZheGou, "class rule"},
    {C::ShuZheZheGou, "shuzhezhegou", "竖折折钩", "shù zhé zhé gōu",
     "vertical, fold and curved hook", "竖折折钩", C::ShuZheZheGou, "class rule"},
    {C::HengXieGou, "hengxiegou", "横斜钩", "héng xié gōu", "horizontal and curved hook", "横斜钩",
     C::HengXieGou, "class rule"},
    {C::Shu, "shu", "竖", "shù", "vertical", "竖", C::Heng, ""},
    {C::Pie, "pie", "撇", "piě", "left-falling, medium (250–450 units)", "撇", C::ChangPie,
     "length 250–450"},
    {C::Dian, "dian", "点", "diǎn", "dot", "点", C::Heng, ""},
    {C::HengZhe, "hengzhe", "横折", "héng zhé", "horizontal and fold", "横折", C::HengZheGou, ""},
    {C::Ti, "ti", "提", "tí", "rising", "提", C::Heng, ""},
    {C::HengGou, "henggou", "横钩", "héng gōu", "horizontal and hook", "横撇|横钩", C::HengZheGou,
     "vertical extent < 250"},
    {C::ShuGou, "shugou", "竖钩", "shù gōu", "vertical and hook", "竖钩", C::ChangPie, ""},
    {C::ZuoDian, "zuodian", "左点", "zuǒ diǎn", "left dot", "点2", C::Heng, ""},
    {C::PieZhe, "piezhe", "撇折", "piě zhé", "left-falling and fold", "撇折", C::ShuWanGou, ""},
    {C::ShuTi, "shuti", "竖提", "shù tí", "vertical and rising", "竖提", C::ShuWanGou, ""},
    {C::ShuWan, "shuwan", "竖弯", "shù wān", "vertical and bend", "竖弯", C::ShuWanGou, ""},
    {C::XieGou, "xiegou", "斜钩", "xié gōu", "slanting hook", "斜钩|卧钩", C::Na,
     "vertical extent ≥ 330"},
    {C::WoGou, "wogou", "卧钩", "wò gōu", "lying hook", "斜钩|卧钩", C::ShuWanGou,
     "vertical extent < 330"},
    {C::PieDian, "piedian", "撇点", "piě diǎn", "left-falling and dot", "撇点", C::Na, ""},
    {C::HengZheZheZheGou, "hengzhezhezhegou", "横折折折钩", "héng zhé zhé zhé gōu",
     "horizontal, three folds and hook", "横折折折钩|横撇弯钩", C::ChangPie,
     "horizontal extent ≥ 260"},
    {C::HengPieWanGou, "hengpiewangou", "横撇弯钩", "héng piě wān gōu",
     "horizontal, left-falling, bend and hook", "横折折折钩|横撇弯钩", C::ChangPie,
     "horizontal extent < 260"},
    {C::HengZheZhePie, "hengzhezhepie", "横折折撇", "héng zhé zhé piě",
     "horizontal, two folds and left-falling", "横折折撇", C::HengPie, ""},
    {C::HengZheTi, "hengzheti", "横折提", "héng zhé tí", "horizontal, fold and rising", "横折提",
     C::HengXieGou, ""},
    {C::WanGou, "wangou", "弯钩", "wān gōu", "curved hook", "弯钩", C::ChangPie, ""},
    {C::HengZheZhe, "hengzhezhe", "横折折|横折弯", "héng zhé zhé | héng zhé wān",
     "horizontal and two folds, or fold and bend", "横折折|横折弯", C::Na,
     "not split: 47 strokes, the two parts do not separate on the median"},
    {C::ShuZhePie, "shuzhepie", "竖折撇|竖折折", "shù zhé piě | shù zhé zhé",
     "vertical, fold and left-falling, or two folds", "竖折撇|竖折折", C::Na,
     "not split: 10 strokes"},
    {C::HengZheZheZhe, "hengzhezhezhe", "横折折折", "héng zhé zhé zhé",
     "horizontal and three folds", "横折折折", C::ChangPie, ""},
}};

// The nine classes, the table's first rows.
constexpr std::array<StrokeClassInfo, kStrokeClassCount> kClasses = [] {
    std::array<StrokeClassInfo, kStrokeClassCount> classes{};
    for (std::size_t i = 0; i < classes.size(); ++i) {
        classes[i] = kTypes[i];
    }
    return classes;
}();

// The class rules' length thresholds (docs/dataset.md), in font units of the 1024-unit box.
constexpr double kShortPieMaxLength = 250;
constexpr double kLongPieMinLength = 450;
constexpr float kHengPieMinVerticalExtent = 250;

// The splits of the other compound names, on the median's extent in font units: the two parts
// of each name fall into separate clusters of the 6,807 characters' medians with a gap at these
// values (斜钩 as in 戈 spans 350–850 units vertically, 卧钩 as in 心 100–320; 横折折折钩 as in 乃
// spans 300–600 units across, 横撇弯钩 as in 阝 100–250).
constexpr float kXieGouMinHeight = 330;
constexpr float kZheZheZheGouMinWidth = 260;

}  // namespace

const std::array<StrokeClassInfo, kStrokeClassCount>& strokeClassTable() {
    return kClasses;
}

const std::array<StrokeClassInfo, kStrokeTypeCount>& strokeTypeTable() {
    return kTypes;
}

const StrokeClassInfo& strokeClassInfo(StrokeClass stroke) {
    return kTypes[static_cast<std::size_t>(stroke)];
}

std::string strokeClassId(StrokeClass stroke) {
    return std::string(strokeClassInfo(stroke).id);
}

std::optional<StrokeClass> strokeClassFromId(std::string_view id) {
    for (const StrokeClassInfo& info : kTypes) {
        if (info.id == id) {
            return info.stroke;
        }
    }
    return std::nullopt;
}

std::optional<StrokeClass> classifyStroke(std::string_view cncharName, const Polyline& median) {
    if (cncharName == "撇") {
        const double length = polylineLength(median);
        if (length < kShortPieMaxLength) {
            return StrokeClass::DuanPie;
        }
        if (length > kLongPieMinLength) {
            return StrokeClass::ChangPie;
        }
        return std::nullopt;
    }
    if (cncharName == "横撇|横钩") {
        if (boundsOf(median).height() >= kHengPieMinVerticalExtent) {
            return StrokeClass::HengPie;
        }
        return std::nullopt;
    }
    for (const StrokeClassInfo& info : kClasses) {
        if (info.cncharName == cncharName) {
            return info.stroke;
        }
    }
    return std::nullopt;
}

std::optional<StrokeClass> strokeTypeOfStroke(std::string_view cncharName, const Polyline& median) {
    if (const std::optional<StrokeClass> stroke = classifyStroke(cncharName, median)) {
        return stroke;
    }
    const Bounds extent = boundsOf(median);
    if (cncharName == "撇") {
        return StrokeClass::Pie;  // the class rules took the short and the long ones
    }
    if (cncharName == "横撇|横钩") {
        return StrokeClass::HengGou;  // the class rule took the tall ones
    }
    if (cncharName == "斜钩|卧钩") {
        return extent.height() >= kXieGouMinHeight ? StrokeClass::XieGou : StrokeClass::WoGou;
    }
    if (cncharName == "横折折折钩|横撇弯钩") {
        return extent.width() >= kZheZheZheGouMinWidth ? StrokeClass::HengZheZheZheGou
                                                       : StrokeClass::HengPieWanGou;
    }
    for (std::size_t i = kStrokeClassCount; i < kTypes.size(); ++i) {
        if (kTypes[i].cncharName == cncharName) {
            return kTypes[i].stroke;
        }
    }
    return std::nullopt;
}

}  // namespace calligraphy
