#pragma once

#include <cstddef>
#include <optional>
#include <string_view>
#include <vector>

#include "strokes/stroke_class.h"
#include "strokes/stroke_dataset.h"

namespace calligraphy {

/// Every kind of stroke a character of the dataset needs (issue 15): the nine learned classes,
/// keeping their ids and rules, and one type for each other cnchar name — where a compound
/// name ("横撇|横钩") stands for two strokes the median tells apart, one type for each part.
///
/// A type without a learned class of its own is written by its `writtenBy` class, the one of
/// the nine whose real medians fit the type's real medians best under a similarity transform
/// (Procrustes residual; the table's comment gives the figures): composition places that
/// class's model onto the stroke's median, so rotation and scale come from the stroke itself
/// (竖 is a rotated 横). `ids` are a public interface like the class ids.
struct StrokeTypeInfo {
    std::string_view id;                 ///< e.g. "shu", or a class id ("heng")
    std::string_view hanzi;              ///< e.g. "竖"
    std::string_view pinyin;             ///< e.g. "shù"
    std::string_view english;            ///< e.g. "vertical"
    std::string_view cncharName;         ///< the dataset's name it comes from, compound kept
    std::optional<StrokeClass> learned;  ///< its own class of the nine, when it has one
    StrokeClass writtenBy;               ///< the class whose model writes it (= learned if any)
    std::string_view rule;               ///< how the median picks it out of a compound name
};

/// The table, the nine classes first in their order, then the others by frequency.
const std::vector<StrokeTypeInfo>& strokeTypeTable();

/// The type with this id, if any.
std::optional<std::size_t> strokeTypeFromId(std::string_view id);

/// The type index of one stroke of the dataset: its class when it has one, otherwise its cnchar
/// name (the stroke-type classifier's label, learning/stroke_type_training.h), split by the
/// median where the name is compound. InputError naming the character and the name for a
/// cnchar name the table does not know (a dataset built from other packages).
std::size_t strokeTypeOf(const StrokeDataset& dataset, StrokeRef ref);

}  // namespace calligraphy
