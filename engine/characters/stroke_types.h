// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstddef>
#include <optional>
#include <string_view>

#include "strokes/stroke_class.h"
#include "strokes/stroke_dataset.h"

namespace calligraphy {

/// Every kind of stroke a character of the dataset needs (docs/characters.md): the nine classes and
/// the 22 other types of strokes/stroke_class.h, indexed by their StrokeClass value. A type is
/// written by its own learned model where the run has one, otherwise by its `writtenBy` class
/// (character_models.h): composition places that model onto the stroke's median, so rotation
/// and scale come from the stroke itself (竖 is a rotated 横).
using StrokeTypeInfo = StrokeClassInfo;

/// The type with this id, if any, as an index into strokeTypeTable().
std::optional<std::size_t> strokeTypeFromId(std::string_view id);

/// The type index of one stroke of the dataset (StrokeRecord::type). InputError naming the
/// character and the name for a cnchar name the table does not know (a dataset built from
/// other packages).
std::size_t strokeTypeOf(const StrokeDataset& dataset, StrokeRef ref);

}  // namespace calligraphy
