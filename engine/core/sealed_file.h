// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace calligraphy {

/// The envelope the studio's binary files share (dataset, evaluator model), little-endian:
///   8-byte magic, u32 format version, u32 payload size, u32 CRC-32 (zlib) of the payload,
///   then the payload.
/// The magic ends in CR LF (and ^Z for models) so text-mode mangling is caught as a bad magic.
struct SealedFormat {
    char magic[8];
    std::uint32_t version;
    const char* kind;         ///< in errors: "dataset file", "evaluator model"
    const char* versionName;  ///< in errors: "dataset", "model"
};

/// Header + payload, ready to write.
std::vector<std::uint8_t> sealPayload(const SealedFormat& format,
                                      const std::vector<std::uint8_t>& payload);

/// The payload bytes inside a sealed file.
struct PayloadView {
    const std::uint8_t* data;
    std::size_t size;
};

/// Checks the envelope and returns a view of the payload (into `bytes`). Throws InputError
/// naming `source` for a bad magic, another format version, a size that does not match
/// (truncated or trailing bytes) and a checksum mismatch.
PayloadView openSealedPayload(const std::vector<std::uint8_t>& bytes, const SealedFormat& format,
                              const std::string& source);

}  // namespace calligraphy
