#include "strokes/stroke_class.h"

namespace calligraphy {

namespace {

constexpr std::array<StrokeClassInfo, kStrokeClassCount> kTable{{
    {StrokeClass::Heng, "heng", "横", "héng", "horizontal", "横"},
    {StrokeClass::DuanPie, "duanpie", "短撇", "duǎn piě", "short left-falling", "撇"},
    {StrokeClass::ChangPie, "changpie", "长撇", "cháng piě", "long left-falling", "撇"},
    {StrokeClass::Na, "na", "捺", "nà", "right-falling", "捺"},
    {StrokeClass::HengPie, "hengpie", "横撇", "héng piě", "horizontal and left-falling",
     "横撇|横钩"},
    {StrokeClass::ShuWanGou, "shuwangou", "竖弯钩", "shù wān gōu", "vertical and turn-right hook",
     "竖弯钩"},
    {StrokeClass::HengZheGou, "hengzhegou", "横折钩", "héng zhé gōu", "horizontal, fold and hook",
     "横折钩"},
    {StrokeClass::ShuZheZheGou, "shuzhezhegou", "竖折折钩", "shù zhé zhé gōu",
     "vertical, fold and curved hook", "竖折折钩"},
    {StrokeClass::HengXieGou, "hengxiegou", "横斜钩", "héng xié gōu", "horizontal and curved hook",
     "横斜钩"},
}};

// The length thresholds of DESIGN.md's table, in font units of the 1024-unit box.
constexpr double kShortPieMaxLength = 250;
constexpr double kLongPieMinLength = 450;
constexpr float kHengPieMinVerticalExtent = 250;

}  // namespace

const std::array<StrokeClassInfo, kStrokeClassCount>& strokeClassTable() {
    return kTable;
}

const StrokeClassInfo& strokeClassInfo(StrokeClass stroke) {
    return kTable[static_cast<std::size_t>(stroke)];
}

std::string strokeClassId(StrokeClass stroke) {
    return std::string(strokeClassInfo(stroke).id);
}

std::optional<StrokeClass> strokeClassFromId(std::string_view id) {
    for (const StrokeClassInfo& info : kTable) {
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
    for (const StrokeClassInfo& info : kTable) {
        if (info.cncharName == cncharName) {
            return info.stroke;
        }
    }
    return std::nullopt;
}

}  // namespace calligraphy
