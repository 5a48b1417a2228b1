#include "characters/stroke_types.h"

#include "core/errors.h"
#include "learning/stroke_type_training.h"

namespace calligraphy {

namespace {

using C = StrokeClass;

// The splits of compound names, on the median's extent in font units: the two parts of each
// name fall into separate clusters of the 6,785 characters' medians with a gap at these values
// (斜钩 as in 戈 spans 350–850 units vertically, 卧钩 as in 心 100–320; 横折折折钩 as in 乃 spans
// 300–600 units across, 横撇弯钩 as in 阝 100–250).
constexpr float kXieGouMinHeight = 330;
constexpr float kZheZheZheGouMinWidth = 260;

// writtenBy for the types without a class: the class with the least mean Procrustes residual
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
const std::vector<StrokeTypeInfo> kTable{
    {"heng", "横", "héng", "horizontal", "横", C::Heng, C::Heng, "class rule"},
    {"duanpie", "短撇", "duǎn piě", "short left-falling", "撇", C::DuanPie, C::DuanPie,
     "class rule: length < 250"},
    {"changpie", "长撇", "cháng piě", "long left-falling", "撇", C::ChangPie, C::ChangPie,
     "class rule: length > 450"},
    {"na", "捺", "nà", "right-falling", "捺", C::Na, C::Na, "class rule"},
    {"hengpie", "横撇", "héng piě", "horizontal and left-falling", "横撇|横钩", C::HengPie,
     C::HengPie, "class rule: vertical extent ≥ 250"},
    {"shuwangou", "竖弯钩", "shù wān gōu", "vertical and turn-right hook", "竖弯钩", C::ShuWanGou,
     C::ShuWanGou, "class rule"},
    {"hengzhegou", "横折钩", "héng zhé gōu", "horizontal, fold and hook", "横折钩", C::HengZheGou,
     C::HengZheGou, "class rule"},
    {"shuzhezhegou", "竖折折钩", "shù zhé zhé gōu", "vertical, fold and curved hook", "竖折折钩",
     C::ShuZheZheGou, C::ShuZheZheGou, "class rule"},
    {"hengxiegou", "横斜钩", "héng xié gōu", "horizontal and curved hook", "横斜钩", C::HengXieGou,
     C::HengXieGou, "class rule"},
    {"shu", "竖", "shù", "vertical", "竖", std::nullopt, C::Heng, ""},
    {"pie", "撇", "piě", "left-falling, medium (250–450 units)", "撇", std::nullopt, C::ChangPie,
     "length 250–450"},
    {"dian", "点", "diǎn", "dot", "点", std::nullopt, C::Heng, ""},
    {"hengzhe", "横折", "héng zhé", "horizontal and fold", "横折", std::nullopt, C::HengZheGou, ""},
    {"ti", "提", "tí", "rising", "提", std::nullopt, C::Heng, ""},
    {"henggou", "横钩", "héng gōu", "horizontal and hook", "横撇|横钩", std::nullopt, C::HengZheGou,
     "vertical extent < 250"},
    {"shugou", "竖钩", "shù gōu", "vertical and hook", "竖钩", std::nullopt, C::ChangPie, ""},
    {"zuodian", "左点", "zuǒ diǎn", "left dot", "点2", std::nullopt, C::Heng, ""},
    {"piezhe", "撇折", "piě zhé", "left-falling and fold", "撇折", std::nullopt, C::ShuWanGou, ""},
    {"shuti", "竖提", "shù tí", "vertical and rising", "竖提", std::nullopt, C::ShuWanGou, ""},
    {"shuwan", "竖弯", "shù wān", "vertical and bend", "竖弯", std::nullopt, C::ShuWanGou, ""},
    {"xiegou", "斜钩", "xié gōu", "slanting hook", "斜钩|卧钩", std::nullopt, C::Na,
     "vertical extent ≥ 330"},
    {"wogou", "卧钩", "wò gōu", "lying hook", "斜钩|卧钩", std::nullopt, C::ShuWanGou,
     "vertical extent < 330"},
    {"piedian", "撇点", "piě diǎn", "left-falling and dot", "撇点", std::nullopt, C::Na, ""},
    {"hengzhezhezhegou", "横折折折钩", "héng zhé zhé zhé gōu", "horizontal, three folds and hook",
     "横折折折钩|横撇弯钩", std::nullopt, C::ChangPie, "horizontal extent ≥ 260"},
    {"hengpiewangou", "横撇弯钩", "héng piě wān gōu", "horizontal, left-falling, bend and hook",
     "横折折折钩|横撇弯钩", std::nullopt, C::ChangPie, "horizontal extent < 260"},
    {"hengzhezhepie", "横折折撇", "héng zhé zhé piě", "horizontal, two folds and left-falling",
     "横折折撇", std::nullopt, C::HengPie, ""},
    {"hengzheti", "横折提", "héng zhé tí", "horizontal, fold and rising", "横折提", std::nullopt,
     C::HengXieGou, ""},
    {"wangou", "弯钩", "wān gōu", "curved hook", "弯钩", std::nullopt, C::ChangPie, ""},
    {"hengzhezhe", "横折折|横折弯", "héng zhé zhé | héng zhé wān",
     "horizontal and two folds, or fold and bend", "横折折|横折弯", std::nullopt, C::Na,
     "not split: 47 strokes, the two parts do not separate on the median"},
    {"shuzhepie", "竖折撇|竖折折", "shù zhé piě | shù zhé zhé",
     "vertical, fold and left-falling, or two folds", "竖折撇|竖折折", std::nullopt, C::Na,
     "not split: 10 strokes"},
    {"hengzhezhezhe", "横折折折", "héng zhé zhé zhé", "horizontal and three folds", "横折折折",
     std::nullopt, C::ChangPie, ""},
};

std::size_t indexOf(std::string_view id) {
    // Only called with the table's own ids, so a miss is a programming error.
    const auto found = strokeTypeFromId(id);
    if (!found) {
        throw std::logic_error("stroke type table has no id " + std::string(id));
    }
    return *found;
}

}  // namespace

const std::vector<StrokeTypeInfo>& strokeTypeTable() {
    return kTable;
}

std::optional<std::size_t> strokeTypeFromId(std::string_view id) {
    for (std::size_t i = 0; i < kTable.size(); ++i) {
        if (kTable[i].id == id) {
            return i;
        }
    }
    return std::nullopt;
}

std::size_t strokeTypeOf(const StrokeDataset& dataset, StrokeRef ref) {
    const StrokeRecord& stroke = dataset.stroke(ref);
    if (stroke.stroke) {
        return static_cast<std::size_t>(*stroke.stroke);
    }
    // The classifier's label: a class id, another cnchar name, or none for the 撇 between the
    // short and the long length rules.
    const std::optional<std::string> label = strokeTypeLabelOf(dataset, ref);
    if (!label) {
        return indexOf("pie");
    }
    const Bounds extent = boundsOf(stroke.median);
    if (*label == "横撇|横钩") {
        return indexOf("henggou");  // the class rule sent the tall ones to hengpie
    }
    if (*label == "斜钩|卧钩") {
        return indexOf(extent.height() >= kXieGouMinHeight ? "xiegou" : "wogou");
    }
    if (*label == "横折折折钩|横撇弯钩") {
        return indexOf(extent.width() >= kZheZheZheGouMinWidth ? "hengzhezhezhegou"
                                                               : "hengpiewangou");
    }
    for (std::size_t i = kStrokeClassCount; i < kTable.size(); ++i) {
        if (kTable[i].cncharName == *label) {
            return i;
        }
    }
    throw InputError("character " + dataset.character(ref).utf8() + ", stroke " +
                     std::to_string(ref.stroke + 1) + ": no stroke type for the cnchar name \"" +
                     *label + "\"");
}

}  // namespace calligraphy
