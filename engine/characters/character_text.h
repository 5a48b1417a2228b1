// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "strokes/stroke_dataset.h"

namespace calligraphy {

/// The most characters one text may hold: a sheet of 2,000 characters is already ~100 MB of
/// images; more is a mistake rather than a text (a file pasted by accident).
inline constexpr std::size_t kMaxTextCharacters = 2000;

/// The dataset characters of a UTF-8 text, in order; spaces, tabs and line breaks are skipped.
/// InputError for an empty text, invalid UTF-8 (naming the byte offset), more than
/// kMaxTextCharacters characters (with the count), or a character the dataset does not have —
/// naming it, its code point and its position, e.g. `character 2 of the text, "a" (U+0061), is
/// not in the dataset (6,807 characters …)`.
std::vector<std::uint32_t> parseCharacterText(const StrokeDataset& dataset,
                                              const std::string& utf8);

/// "U+6C38".
std::string codepointLabel(char32_t codepoint);

}  // namespace calligraphy
