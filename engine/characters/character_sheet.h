// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <vector>

#include "core/color_image.h"
#include "core/gray_image.h"

namespace calligraphy {

/// Pictures of written characters on practice paper: each em square in a cell of a 田字格
/// (a red square with its two dashed centre lines), the written ink black on warm paper.
/// Images are em-square rasters as writeCharacter and glyphImage make them (row 0 = the em
/// box's top), drawn as they are: never flipped.

/// The written character (left) beside the font's glyph (right), each in its own cell.
ColorImage characterBesideGlyph(const GrayImage& written, const GrayImage& glyph);

/// The written characters in rows of `columns` cells, left to right, top to bottom, each over its
/// glyph as a faint grey ghost (so a stroke off its place shows). The images must all be square
/// and of one size, `glyphs` as many as `written`; std::invalid_argument otherwise.
ColorImage characterSheet(const std::vector<const GrayImage*>& written,
                          const std::vector<const GrayImage*>& glyphs, int columns);

}  // namespace calligraphy
