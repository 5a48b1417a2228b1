// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "evaluation/stroke_evaluator.h"

namespace calligraphy {

/// The evaluator model file (.cae), format version 1, little-endian:
///
///   "CSCAE\r\n\x1a"        8-byte magic
///   u32 format version      kModelFormatVersion
///   u32 payload size
///   u32 CRC-32 of payload
///   payload:
///     string  class id ("heng", …)
///     varint n, n × string  architecture, one AutoEncoder layer description per line
///     string  training record (JSON: seed, epochs, best epoch, loss history, data source)
///     varint n, n × tensor: string name ("layer6.weight"), 4 × varint dims (NCHW),
///                           dims' product × float32 (IEEE 754, little-endian)
///
/// Written atomically (temporary file + rename), so a crash never leaves half a model.
inline constexpr std::uint32_t kModelFormatVersion = 1;

std::vector<std::uint8_t> encodeEvaluator(StrokeEvaluator& evaluator);
void saveEvaluator(StrokeEvaluator& evaluator, const std::filesystem::path& path);

/// Loads and validates a model; `source` names it in errors. InputError for: a bad magic,
/// another format version, a truncated payload, a checksum mismatch, an unknown class, an
/// architecture other than this build's AutoEncoder, a tensor of the wrong name or shape,
/// or a non-finite weight.
StrokeEvaluator decodeEvaluator(const std::vector<std::uint8_t>& bytes, const std::string& source);
StrokeEvaluator loadEvaluator(const std::filesystem::path& path);
/// loadEvaluator, and InputError naming the file when it holds another class's evaluator
/// (a `na.cae` renamed `heng.cae`).
StrokeEvaluator loadEvaluatorFor(const std::filesystem::path& path, StrokeClass expected);

/// MODELS/<class>.cae, the layout `--batch train-evaluator --out MODELS` writes.
std::filesystem::path evaluatorPath(const std::filesystem::path& folder, StrokeClass stroke);

}  // namespace calligraphy
