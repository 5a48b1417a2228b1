// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "strokes/outline.h"
#include "strokes/stroke_class.h"

namespace calligraphy {

/// Which side of the by-character split a character is on. No model trains on Test.
enum class Split : std::uint8_t { Train = 0, Test = 1 };

std::string_view splitName(Split split);  ///< "train" / "test"

/// One stroke of a source character, in font units (see Point2).
struct StrokeRecord {
    OutlinePath outline;                ///< the filled shape of the stroke
    Polyline median;                    ///< its centre line, in writing order
    std::uint16_t nameIndex = 0;        ///< into StrokeDataset::strokeNames() (cnchar's name)
    std::optional<StrokeClass> stroke;  ///< its class, if it is in one of the nine
    /// Its type (strokeTypeOfStroke): its class if it has one, else by name and median (one
    /// of the types beyond the nine); set by StrokeDataset. Unset for a cnchar name the type
    /// table does not know, and for a stroke the data leaves out of the class its name has.
    std::optional<StrokeClass> type;
};

/// A source character with all its strokes in writing order, whether classified or not, so
/// that the whole character can be drawn around one of its strokes.
struct CharacterRecord {
    char32_t codepoint = 0;
    Split split = Split::Train;
    std::vector<StrokeRecord> strokes;

    std::string utf8() const;
};

/// Names one stroke of the dataset: the character's index and the stroke's index in it.
struct StrokeRef {
    std::uint32_t character = 0;
    std::uint16_t stroke = 0;

    bool operator==(const StrokeRef& other) const {
        return character == other.character && stroke == other.stroke;
    }
};

/// The real stroke dataset (built from hanzi-writer-data and cnchar-order, see
/// dataset_builder.h), immutable once made. Characters are sorted by code point.
class StrokeDataset {
  public:
    StrokeDataset() = default;
    StrokeDataset(std::map<std::string, std::string> provenance,
                  std::vector<std::string> strokeNames, std::vector<CharacterRecord> characters);

    /// Where the data came from: package names → versions, plus builder facts.
    const std::map<std::string, std::string>& provenance() const { return provenance_; }
    const std::vector<std::string>& strokeNames() const { return strokeNames_; }
    const std::vector<CharacterRecord>& characters() const { return characters_; }

    const CharacterRecord& character(StrokeRef ref) const { return characters_[ref.character]; }
    const StrokeRecord& stroke(StrokeRef ref) const {
        return characters_[ref.character].strokes[ref.stroke];
    }
    const std::string& strokeName(StrokeRef ref) const {
        return strokeNames_[stroke(ref).nameIndex];
    }

    /// Every stroke of a class or type on one side of the split, in character order then stroke
    /// order.
    const std::vector<StrokeRef>& strokesOf(StrokeClass stroke, Split split) const {
        return index_[static_cast<std::size_t>(stroke)][static_cast<std::size_t>(split)];
    }

    /// The character with this UTF-8 text (one character), if the dataset has it.
    std::optional<std::uint32_t> findCharacter(std::string_view utf8) const;

    std::size_t strokeCount() const;

  private:
    std::map<std::string, std::string> provenance_;
    std::vector<std::string> strokeNames_;
    std::vector<CharacterRecord> characters_;
    std::array<std::array<std::vector<StrokeRef>, 2>, kStrokeTypeCount> index_;
};

/// UTF-8 encoding of one code point.
std::string encodeUtf8(char32_t codepoint);
/// Decodes a string holding exactly one UTF-8 character; nullopt otherwise, and for what is not
/// valid UTF-8: an overlong form, a surrogate (U+D800…U+DFFF), a code point above U+10FFFF.
std::optional<char32_t> decodeSingleUtf8(std::string_view text);

}  // namespace calligraphy
