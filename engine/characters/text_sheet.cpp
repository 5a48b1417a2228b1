// SPDX-License-Identifier: Apache-2.0
#include "characters/text_sheet.h"

#include <cmath>
#include <sstream>

#include "characters/stroke_types.h"
#include "core/errors.h"
#include "strokes/stroke_dataset.h"

namespace calligraphy {

const char* textDirectionName(TextDirection direction) {
    return direction == TextDirection::Rows ? "rows" : "columns";
}

TextDirection textDirectionFromName(const std::string& name) {
    if (name == "rows") {
        return TextDirection::Rows;
    }
    if (name == "columns") {
        return TextDirection::Columns;
    }
    throw InputError("layout \"" + name +
                     "\": must be rows (left to right, top to bottom) or columns (top to bottom, "
                     "right to left)");
}

TextSheet layTextSheet(std::size_t count, const TextSheetLayout& layout) {
    if (count == 0) {
        throw InputError("text sheet: no characters to lay out");
    }
    if (!(layout.gapMm >= 0) || !std::isfinite(layout.gapMm)) {
        throw InputError("text sheet: the gap must be a number of mm ≥ 0");
    }
    const auto n = static_cast<int>(count);
    const int perLine = layout.perLine > 0
                            ? layout.perLine
                            : static_cast<int>(std::ceil(std::sqrt(static_cast<double>(count))));
    const int lines = (n + perLine - 1) / perLine;
    // Along a line and across lines, in boxes.
    const int along = std::min(n, perLine), across = lines;
    const bool rows = layout.direction == TextDirection::Rows;
    const int columns = rows ? along : across, rowCount = rows ? across : along;
    const double pitch = layout.boxMm + layout.gapMm;
    const double width = columns * pitch - layout.gapMm, height = rowCount * pitch - layout.gapMm;

    TextSheet sheet;
    sheet.board = boardWritingSetup(width, height, layout.boxMm);
    const double left = (sheet.board.board.width - width) / 2;
    const double top = (sheet.board.board.height + height) / 2;  // board y is up
    for (int i = 0; i < n; ++i) {
        const int line = i / perLine, place = i % perLine;
        // Rows: column = place, row = line. Columns: the first line is the rightmost column.
        const int column = rows ? place : columns - 1 - line;
        const int row = rows ? line : place;
        WritingSetup cell = sheet.board;
        cell.mapping.originX = left + column * pitch;
        cell.mapping.originY = top - row * pitch - layout.boxMm;
        try {
            checkWritingSetup(cell);
        } catch (const InputError& error) {
            std::ostringstream why;
            why << "text sheet: character " << i + 1 << " of " << n << " ("
                << textDirectionName(layout.direction) << ", " << perLine << " per line, "
                << layout.boxMm << " mm boxes): " << error.what()
                << " (try fewer characters per line, a smaller --size or a shorter text)";
            throw InputError(why.str());
        }
        sheet.cells.push_back(cell);
    }
    sheet.board.mapping = sheet.cells.front().mapping;
    return sheet;
}

CharacterMotion planTextMotion(const TextSheet& sheet,
                               const std::vector<ComposedCharacter>& characters) {
    if (characters.size() != sheet.cells.size()) {
        throw std::invalid_argument("planTextMotion: " + std::to_string(characters.size()) +
                                    " characters for a sheet of " +
                                    std::to_string(sheet.cells.size()));
    }
    CharacterMotion motion;
    for (std::size_t i = 0; i < characters.size(); ++i) {
        appendCharacterMotion(sheet.cells[i], characters[i], motion);
    }
    return motion;
}

std::vector<ToolPath> textToolPaths(const TextSheet& sheet,
                                    const std::vector<ComposedCharacter>& characters) {
    const CharacterMotion motion = planTextMotion(sheet, characters);
    std::vector<ToolPath> paths;
    std::size_t next = 0;
    for (const ComposedCharacter& character : characters) {
        const std::string glyph = encodeUtf8(character.codepoint);
        for (std::size_t s = 0; s < character.strokes.size(); ++s, ++next) {
            const auto [begin, end] = motion.strokes[next];
            ToolPath path;
            path.label = glyph + " " + std::to_string(s + 1) + "/" +
                         std::to_string(character.strokes.size()) + " " +
                         std::string(strokeTypeTable()[character.strokes[s].type].hanzi);
            path.timeStep = motion.motion.timeStep;
            path.board.assign(motion.motion.boardTip.begin() + static_cast<std::ptrdiff_t>(begin),
                              motion.motion.boardTip.begin() + static_cast<std::ptrdiff_t>(end));
            paths.push_back(std::move(path));
        }
    }
    return paths;
}

}  // namespace calligraphy
