// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <string>

#include "learning/stroke_learner.h"

namespace calligraphy {

/// What a learning run holds in memory at its peak, estimated from its settings alone so that a
/// setting too large for the machine is refused before any work (not met by std::bad_alloc
/// after minutes). Each generation writes the trials and re-scores the targets — 2·Np·l strokes,
/// each a 28×28 float image kept twice (the batch and the fitness's copy of it) — and the run
/// keeps its history (G lines), the population, its trials and the stage images. Scoring is
/// chunked (StrokeEvaluator::score), so the network's activations do not grow with Np·l.
struct LearnMemoryEstimate {
    std::uint64_t strokesPerGeneration = 0;
    std::uint64_t bytes = 0;
};
LearnMemoryEstimate estimateLearnMemory(const LearnSettings& settings);

/// The memory this process may use: the machine's physical memory, or the address-space limit
/// (ulimit -v) where that is lower.
std::uint64_t usableMemoryBytes();

/// InputError with the figure ("… needs about 58.2 TiB … this machine has 7.8 GiB") when the
/// estimate exceeds `usable`.
void checkLearnMemory(const LearnSettings& settings, std::uint64_t usable = usableMemoryBytes());

/// "1.5 GiB", "230 MiB": a byte count for messages.
std::string describeBytes(double bytes);

}  // namespace calligraphy
