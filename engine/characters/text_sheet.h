// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "characters/character_writer.h"
#include "machine/machine_program.h"

namespace calligraphy {

/// How a text is laid out on one board: rows written left to right, one under another (the
/// modern way), or columns written top to bottom, the first at the right (the traditional way).
enum class TextDirection { Rows, Columns };
const char* textDirectionName(TextDirection direction);  ///< "rows" / "columns"
/// InputError naming the value and the two choices.
TextDirection textDirectionFromName(const std::string& name);

struct TextSheetLayout {
    TextDirection direction = TextDirection::Rows;
    int perLine = 0;   ///< characters per row or column; 0: a square-ish block (⌈√n⌉)
    double gapMm = 5;  ///< between neighbouring character boxes
    double boxMm = kDefaultCharacterBoxMm;
};

/// A text's board: each character's box on it, all of the layout's size.
struct TextSheet {
    /// The board holding every box, centred where the stroke box is; its mapping is the first
    /// character's box.
    WritingSetup board;
    /// Per character, in the text's order: the set-up writing into its box (the board above
    /// with the mapping's origin moved).
    std::vector<WritingSetup> cells;
};

/// Lays out `count` characters. InputError for a count of 0, a gap that is negative or not a
/// number, a box refused by characterWritingSetup, or a box the arm cannot reach — naming the
/// character (its place in the text), the point and why, and what to change.
TextSheet layTextSheet(std::size_t count, const TextSheetLayout& layout);

/// The arm's whole movement for the text: each character as planCharacterMotion plans it in
/// its box, with pen-up travel at hover height between characters. `strokes` lists every
/// stroke of every character, in writing order.
CharacterMotion planTextMotion(const TextSheet& sheet,
                               const std::vector<ComposedCharacter>& characters);

/// The text's strokes as a machine follows them (board frame), labelled "永 1/5 点" and so on.
std::vector<ToolPath> textToolPaths(const TextSheet& sheet,
                                    const std::vector<ComposedCharacter>& characters);

}  // namespace calligraphy
