// SPDX-License-Identifier: Apache-2.0
#include "strokes/stroke_dataset.h"

#include <algorithm>

namespace calligraphy {

std::string_view splitName(Split split) {
    return split == Split::Train ? "train" : "test";
}

std::string CharacterRecord::utf8() const {
    return encodeUtf8(codepoint);
}

StrokeDataset::StrokeDataset(std::map<std::string, std::string> provenance,
                             std::vector<std::string> strokeNames,
                             std::vector<CharacterRecord> characters)
    : provenance_(std::move(provenance)),
      strokeNames_(std::move(strokeNames)),
      characters_(std::move(characters)) {
    for (std::uint32_t c = 0; c < characters_.size(); ++c) {
        CharacterRecord& character = characters_[c];
        for (std::uint16_t s = 0; s < character.strokes.size(); ++s) {
            StrokeRecord& stroke = character.strokes[s];
            // A stroke in a class has that type; the others are typed by name and median —
            // never as one of the nine, which the data's own class field decides.
            stroke.type = stroke.stroke;
            if (!stroke.type && stroke.nameIndex < strokeNames_.size()) {
                const auto type = strokeTypeOfStroke(strokeNames_[stroke.nameIndex], stroke.median);
                if (type && !isPaperClass(*type)) {
                    stroke.type = type;
                }
            }
            if (stroke.type) {
                index_[static_cast<std::size_t>(*stroke.type)]
                      [static_cast<std::size_t>(character.split)]
                          .push_back({c, s});
            }
        }
    }
}

std::optional<std::uint32_t> StrokeDataset::findCharacter(std::string_view utf8) const {
    const auto codepoint = decodeSingleUtf8(utf8);
    if (!codepoint) {
        return std::nullopt;
    }
    const auto found = std::lower_bound(
        characters_.begin(), characters_.end(), *codepoint,
        [](const CharacterRecord& record, char32_t value) { return record.codepoint < value; });
    if (found == characters_.end() || found->codepoint != *codepoint) {
        return std::nullopt;
    }
    return static_cast<std::uint32_t>(found - characters_.begin());
}

std::size_t StrokeDataset::strokeCount() const {
    std::size_t count = 0;
    for (const CharacterRecord& character : characters_) {
        count += character.strokes.size();
    }
    return count;
}

std::string encodeUtf8(char32_t codepoint) {
    std::string out;
    if (codepoint < 0x80) {
        out += static_cast<char>(codepoint);
    } else if (codepoint < 0x800) {
        out += static_cast<char>(0xC0 | (codepoint >> 6));
        out += static_cast<char>(0x80 | (codepoint & 0x3F));
    } else if (codepoint < 0x10000) {
        out += static_cast<char>(0xE0 | (codepoint >> 12));
        out += static_cast<char>(0x80 | ((codepoint >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (codepoint & 0x3F));
    } else {
        out += static_cast<char>(0xF0 | (codepoint >> 18));
        out += static_cast<char>(0x80 | ((codepoint >> 12) & 0x3F));
        out += static_cast<char>(0x80 | ((codepoint >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (codepoint & 0x3F));
    }
    return out;
}

std::optional<char32_t> decodeSingleUtf8(std::string_view text) {
    if (text.empty()) {
        return std::nullopt;
    }
    const auto lead = static_cast<unsigned char>(text[0]);
    std::size_t length = 0;
    char32_t value = 0;
    if (lead < 0x80) {
        length = 1;
        value = lead;
    } else if ((lead & 0xE0) == 0xC0) {
        length = 2;
        value = lead & 0x1F;
    } else if ((lead & 0xF0) == 0xE0) {
        length = 3;
        value = lead & 0x0F;
    } else if ((lead & 0xF8) == 0xF0) {
        length = 4;
        value = lead & 0x07;
    } else {
        return std::nullopt;
    }
    if (text.size() != length) {
        return std::nullopt;
    }
    for (std::size_t i = 1; i < length; ++i) {
        const auto byte = static_cast<unsigned char>(text[i]);
        if ((byte & 0xC0) != 0x80) {
            return std::nullopt;
        }
        value = (value << 6) | (byte & 0x3F);
    }
    // Valid UTF-8 only (RFC 3629): the shortest form (an overlong C0 80 is not a NUL), no
    // UTF-16 surrogate, nothing above U+10FFFF.
    static constexpr char32_t kSmallest[] = {0, 0, 0x80, 0x800, 0x10000};
    if (value < kSmallest[length] || (value >= 0xD800 && value <= 0xDFFF) || value > 0x10FFFF) {
        return std::nullopt;
    }
    return value;
}

}  // namespace calligraphy
