// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "strokes/stroke_dataset.h"

namespace calligraphy {

/// The stroke dataset file (.csds), format version 1. Little-endian throughout:
///
///   "CSDSET\r\n"           8-byte magic (the CR LF catches text-mode mangling)
///   u32 format version      kDatasetFormatVersion
///   u32 payload size        bytes that follow the checksum
///   u32 CRC-32 of payload   (zlib's crc32)
///   payload:
///     varint n, n × (string key, string value)      provenance
///     varint n, n × string                          cnchar stroke names
///     varint n, n × character:
///       varint code point, u8 split (0 train, 1 test), varint stroke count, then per stroke:
///         varint name index, u8 class (0–8, 255 = none),
///         varint verb count, the verbs as u8 (PathVerb),
///         the outline points as zig-zag varint deltas from the previous point (x then y),
///         varint median length, the median points likewise.
///
/// Coordinates are hanzi-writer-data's font units (1024-unit box, y up) stored as integer
/// quarter units, which is exact for every value the used characters have: the file is
/// resolution-independent and lossless. Strings are length-prefixed UTF-8.
inline constexpr std::uint32_t kDatasetFormatVersion = 1;

std::vector<std::uint8_t> encodeDataset(const StrokeDataset& dataset);

/// Decodes and validates a dataset. `source` names it in errors. Throws InputError on a bad
/// magic, another format version, a size or checksum mismatch, an out-of-range index or
/// class, a non-integer coordinate, or characters out of order.
StrokeDataset decodeDataset(const std::vector<std::uint8_t>& bytes, const std::string& source);

StrokeDataset loadDatasetFile(const std::filesystem::path& path);
void saveDatasetFile(const StrokeDataset& dataset, const std::filesystem::path& path);

/// Before building a dataset for `path`: InputError "<what> PATH: …" when it cannot be written
/// (checkWritableFile: a folder, a read-only or full place) or when a file there is not a
/// dataset file (it does not begin with the dataset's magic): nothing is replaced that the
/// project did not write. An earlier dataset file, or an empty file, there is replaced.
void checkDatasetOutput(const std::filesystem::path& path, const std::string& what);

/// The dataset shipped with the studio (resources/dataset/strokes.csds, embedded in the
/// engine at build time), decoded once and shared.
const StrokeDataset& defaultDataset();

}  // namespace calligraphy
