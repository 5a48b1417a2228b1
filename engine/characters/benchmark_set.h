// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <vector>

#include "strokes/stroke_dataset.h"

namespace calligraphy {

inline constexpr std::uint64_t kBenchmarkSeed = 20190610;

/// The fixed benchmark set of whole characters (docs/characters.md), as dataset indices: 永 (the
/// character of the eight principles), then the 100 test-split characters with the most strokes
/// (ties by code point), then 100 other test-split characters drawn with `seed` — none twice. No
/// model trains on the test split. Fewer where the dataset has fewer test characters; 永 only if it
/// has it.
std::vector<std::uint32_t> characterBenchmarkSet(const StrokeDataset& dataset,
                                                 std::uint64_t seed = kBenchmarkSeed);

}  // namespace calligraphy
