#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "strokes/outline.h"

namespace calligraphy {

/// The nine stroke classes of the paper's §4.1 (Fig. 5, rows a–i), in the paper's order.
enum class StrokeClass : std::uint8_t {
    Heng = 0,      ///< (a) horizontal
    DuanPie,       ///< (b) short left-falling
    ChangPie,      ///< (c) long left-falling
    Na,            ///< (d) right-falling
    HengPie,       ///< (e) horizontal and left-falling
    ShuWanGou,     ///< (f) vertical and turn-right hook
    HengZheGou,    ///< (g) horizontal, fold and hook
    ShuZheZheGou,  ///< (h) vertical, fold and curved hook
    HengXieGou,    ///< (i) horizontal and curved hook
};

inline constexpr int kStrokeClassCount = 9;

/// Everything the studio shows about a class. `id` is a public interface (file names, the
/// batch command line); the other fields are for people.
struct StrokeClassInfo {
    StrokeClass stroke;
    std::string_view id;          ///< e.g. "hengzhegou"
    std::string_view hanzi;       ///< e.g. "横折钩"
    std::string_view pinyin;      ///< e.g. "héng zhé gōu"
    std::string_view english;     ///< the paper's name, e.g. "horizontal, fold and hook"
    std::string_view cncharName;  ///< the stroke name cnchar-order gives, e.g. "横折钩"
};

/// The class table, indexed by the enum's value.
const std::array<StrokeClassInfo, kStrokeClassCount>& strokeClassTable();

const StrokeClassInfo& strokeClassInfo(StrokeClass stroke);

/// The class's id as a string ("hengzhegou"): file names, messages.
std::string strokeClassId(StrokeClass stroke);

/// The class with this id, if any ("heng", "duanpie", …).
std::optional<StrokeClass> strokeClassFromId(std::string_view id);

/// The class rules of DESIGN.md, on a stroke's cnchar name and its median polyline in font
/// units: 撇 is short (length < 250) or long (length > 450) and otherwise in no class;
/// 横撇|横钩 counts as 横撇 only when the median spans at least 250 units vertically.
/// Returns no class for every other stroke (点, 竖, …).
std::optional<StrokeClass> classifyStroke(std::string_view cncharName, const Polyline& median);

}  // namespace calligraphy
