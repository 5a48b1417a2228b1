// SPDX-License-Identifier: Apache-2.0
#include "characters/character_text.h"

#include <cstdio>

#include "core/errors.h"

namespace calligraphy {

namespace {

// Bytes of the UTF-8 sequence a lead byte starts (0: not a lead byte).
std::size_t sequenceLength(unsigned char lead) {
    if (lead < 0x80) {
        return 1;
    }
    if ((lead & 0xE0) == 0xC0) {
        return 2;
    }
    if ((lead & 0xF0) == 0xE0) {
        return 3;
    }
    if ((lead & 0xF8) == 0xF0) {
        return 4;
    }
    return 0;
}

bool isLayoutSpace(char32_t c) {
    return c == U' ' || c == U'\t' || c == U'\n' || c == U'\r' || c == U'\u3000';
}

}  // namespace

std::string codepointLabel(char32_t codepoint) {
    char text[16];
    std::snprintf(text, sizeof text, "U+%04X", static_cast<unsigned>(codepoint));
    return text;
}

std::vector<std::uint32_t> parseCharacterText(const StrokeDataset& dataset,
                                              const std::string& utf8) {
    std::vector<std::uint32_t> characters;
    std::size_t position = 0;
    for (std::size_t offset = 0; offset < utf8.size();) {
        const std::size_t length = sequenceLength(static_cast<unsigned char>(utf8[offset]));
        const auto codepoint =
            length == 0 || offset + length > utf8.size()
                ? std::nullopt
                : decodeSingleUtf8(std::string_view(utf8).substr(offset, length));
        if (!codepoint) {
            throw InputError("text: invalid UTF-8 at byte " + std::to_string(offset + 1));
        }
        const std::string_view piece = std::string_view(utf8).substr(offset, length);
        offset += length;
        if (isLayoutSpace(*codepoint)) {
            continue;
        }
        ++position;
        if (position > kMaxTextCharacters) {
            std::size_t total = position;
            for (; offset < utf8.size(); ++offset) {
                total += (static_cast<unsigned char>(utf8[offset]) & 0xC0) != 0x80 ? 1 : 0;
            }
            throw InputError("text: " + std::to_string(total) + " characters, more than the " +
                             std::to_string(kMaxTextCharacters) + " one text may hold");
        }
        const auto found = dataset.findCharacter(piece);
        if (!found) {
            throw InputError(
                "text: character " + std::to_string(position) + ", \"" + std::string(piece) +
                "\" (" + codepointLabel(*codepoint) + "), is not in the dataset (" +
                std::to_string(dataset.characters().size()) + " characters with stroke data)");
        }
        characters.push_back(*found);
    }
    if (characters.empty()) {
        throw InputError("text: empty (give at least one character of the dataset)");
    }
    return characters;
}

}  // namespace calligraphy
