// SPDX-License-Identifier: Apache-2.0
#include "characters/benchmark_set.h"

#include <algorithm>
#include <set>

#include "core/random.h"

namespace calligraphy {

namespace {

constexpr std::size_t kRichest = 100;
constexpr std::size_t kRandom = 100;

}  // namespace

std::vector<std::uint32_t> characterBenchmarkSet(const StrokeDataset& dataset, std::uint64_t seed) {
    std::vector<std::uint32_t> chosen;
    std::set<std::uint32_t> taken;
    if (const auto yong = dataset.findCharacter("永")) {
        chosen.push_back(*yong);
        taken.insert(*yong);
    }
    const auto& characters = dataset.characters();
    std::vector<std::uint32_t> test;
    for (std::uint32_t c = 0; c < characters.size(); ++c) {
        if (characters[c].split == Split::Test && taken.count(c) == 0) {
            test.push_back(c);
        }
    }
    // Characters are sorted by code point, so a stable sort breaks ties by it.
    std::vector<std::uint32_t> richest = test;
    std::stable_sort(richest.begin(), richest.end(), [&](std::uint32_t a, std::uint32_t b) {
        return characters[a].strokes.size() > characters[b].strokes.size();
    });
    richest.resize(std::min(richest.size(), kRichest));
    for (std::uint32_t c : richest) {
        chosen.push_back(c);
        taken.insert(c);
    }
    std::vector<std::uint32_t> rest;
    for (std::uint32_t c : test) {
        if (taken.count(c) == 0) {
            rest.push_back(c);
        }
    }
    Random random(seed);
    for (std::size_t i = 0; i < kRandom && !rest.empty(); ++i) {
        const std::size_t pick = random.below(rest.size());
        chosen.push_back(rest[pick]);
        rest.erase(rest.begin() + static_cast<std::ptrdiff_t>(pick));
    }
    return chosen;
}

}  // namespace calligraphy
