// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "learning/stroke_learner.h"

namespace calligraphy {

/// Version of the checkpoint format. 1 (magic `CSLEARN\n`) had no envelope; 2 is sealed like
/// the model and dataset files (core/sealed_file.h: magic, version, size, CRC-32) and records
/// the fitness kind; 3 adds the style archive and the chosen style variants (read
/// from a version 2 checkpoint as empty); 4 adds the islands and their migration interval (a
/// version 2 or 3 checkpoint is one population).
inline constexpr std::uint32_t kCheckpointFormatVersion = 4;

/// Checkpoint file: the settings, the population, the history and the images, in the sealed
/// envelope (magic `CSLEARN` CR LF ^Z). Deliberately no timings, so an interrupted and an
/// uninterrupted run leave identical checkpoints. InputError when the state is too large for
/// the envelope's 32-bit size.
std::vector<std::uint8_t> encodeCheckpoint(const LearnState& state);

/// InputError naming `source` for: a bad magic, a version-1 checkpoint (made before the
/// checksum: start the run afresh), another version, a truncated file, a checksum mismatch,
/// and any value a run cannot have made — settings outside core/settings_table.h's ranges (the
/// ones `learn` and run.json accept, the seed's included), a member or
/// ω_Δ outside the trajectory model's bounds, a non-finite fitness, a generation beyond G, a
/// history that is not 1…generation, images that are not the evaluator's 28×28, stages that do
/// not match the generation, a style archive whose cells are not distinct and in order or whose
/// models lie outside the bounds. Every count is bounded by the settings and the bytes left before
/// anything is allocated.
LearnState decodeCheckpoint(const std::vector<std::uint8_t>& bytes, const std::string& source);

}  // namespace calligraphy
