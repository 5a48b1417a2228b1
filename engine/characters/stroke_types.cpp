// SPDX-License-Identifier: Apache-2.0
#include "characters/stroke_types.h"

#include <string>

#include "core/errors.h"

namespace calligraphy {

std::optional<std::size_t> strokeTypeFromId(std::string_view id) {
    if (const std::optional<StrokeClass> stroke = strokeClassFromId(id)) {
        return static_cast<std::size_t>(*stroke);
    }
    return std::nullopt;
}

std::size_t strokeTypeOf(const StrokeDataset& dataset, StrokeRef ref) {
    const StrokeRecord& stroke = dataset.stroke(ref);
    if (!stroke.type) {
        throw InputError("character " + dataset.character(ref).utf8() + ", stroke " +
                         std::to_string(ref.stroke + 1) +
                         ": no stroke type for the cnchar name \"" + dataset.strokeName(ref) +
                         "\"");
    }
    return static_cast<std::size_t>(*stroke.type);
}

}  // namespace calligraphy
