// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "strokes/stroke_dataset.h"

namespace calligraphy {

/// What a dataset file holds at most, and what each stroke in it must be: one set of rules for
/// the file's reader (decodeDataset) and for `dataset build` (buildDataset), so that the
/// builder refuses, naming the npm file, the character and the field, everything the reader
/// would refuse later — and nothing it writes is a file the studio cannot open.
inline constexpr std::size_t kMaxDatasetStrokeNames = 1000;    ///< cnchar has about 30
inline constexpr std::size_t kMaxCharacterStrokes = 200;       ///< the most in Unicode is 64
inline constexpr std::size_t kMaxStrokePathLength = 1u << 16;  ///< outline commands, median points
/// hanzi-writer-data's coordinates lie in 0…1024 font units; the file stores up to this.
inline constexpr double kMaxDatasetCoordinate = 1e5;
/// An outline enclosing less than this (font units², of a 1024² box) draws no ink.
inline constexpr double kMinOutlineArea = 1;

struct StrokeProblem {
    const char* field;   ///< "outline" or "median"
    std::string reason;  ///< "is an empty path", "encloses no area (…)", …
};

/// Why `stroke` is no stroke of a dataset (nullopt: it is one): an outline that is empty, does
/// not begin with a move, has more than kMaxStrokePathLength commands, a point not finite or
/// beyond ±kMaxDatasetCoordinate, or encloses less than kMinOutlineArea (the shoelace area of
/// its points, sub-path by sub-path: a line drawn there and back, or a point, draws nothing);
/// a median of fewer than two or more than kMaxStrokePathLength points, or a point out of range.
std::optional<StrokeProblem> strokeRecordProblem(const StrokeRecord& stroke);

}  // namespace calligraphy
