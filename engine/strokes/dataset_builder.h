// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <filesystem>

#include "strokes/stroke_dataset.h"

namespace calligraphy {

/// The by-character split: a character is in Test when a 64-bit mix of its code point is
/// 0 mod 5 (about 20 %), otherwise in Train. A pure function of the character, so the split
/// never changes when the sources gain or lose characters.
Split splitOfCharacter(char32_t codepoint);

/// Builds the dataset of the nine stroke classes from the npm packages:
///  - `hanziWriterDataDir`: the `hanzi-writer-data` package folder (one `<char>.json` each
///    with "strokes" (SVG outlines) and "medians");
///  - `strokeNamesJson`: the output of tools/stroke-names.js (cnchar-order's stroke names of
///    every character, and the package versions).
/// A character is used only when cnchar gives as many names as hanzi-writer-data has strokes;
/// every such character is kept, whether or not a stroke of it falls in one of the nine classes
/// (classifyStroke()): 心 and 出 have none, and are written from the other stroke types.
/// Throws InputError naming the file on missing or malformed input.
StrokeDataset buildDataset(const std::filesystem::path& hanziWriterDataDir,
                           const std::filesystem::path& strokeNamesJson);

}  // namespace calligraphy
