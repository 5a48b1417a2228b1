// SPDX-License-Identifier: Apache-2.0
#include "core/sealed_file.h"

#include <cstring>

#include <zlib.h>

#include "core/byte_stream.h"
#include "core/errors.h"

namespace calligraphy {

namespace {

constexpr std::size_t kHeaderSize = 8 + 3 * 4;

std::uint32_t crc32Of(const std::uint8_t* data, std::size_t size) {
    return static_cast<std::uint32_t>(
        ::crc32(::crc32(0L, Z_NULL, 0), data, static_cast<uInt>(size)));
}

}  // namespace

std::vector<std::uint8_t> sealPayload(const SealedFormat& format,
                                      const std::vector<std::uint8_t>& payload) {
    ByteWriter file;
    file.raw(format.magic, sizeof(format.magic));
    file.u32(format.version);
    file.u32(static_cast<std::uint32_t>(payload.size()));
    file.u32(crc32Of(payload.data(), payload.size()));
    file.raw(payload.data(), payload.size());
    return file.take();
}

PayloadView openSealedPayload(const std::vector<std::uint8_t>& bytes, const SealedFormat& format,
                              const std::string& source) {
    if (bytes.size() < kHeaderSize ||
        std::memcmp(bytes.data(), format.magic, sizeof(format.magic)) != 0) {
        throw InputError(source + ": not a Calligraphy Studio " + format.kind + " (bad magic)");
    }
    ByteReader header(bytes.data() + sizeof(format.magic), kHeaderSize - sizeof(format.magic),
                      source);
    const std::uint32_t version = header.u32();
    if (version != format.version) {
        throw InputError(source + ": " + format.versionName + " format version " +
                         std::to_string(version) + " is not supported (this build reads version " +
                         std::to_string(format.version) + ")");
    }
    const std::uint32_t size = header.u32();
    const std::uint32_t checksum = header.u32();
    if (bytes.size() - kHeaderSize != size) {
        throw InputError(source + ": is truncated or has trailing bytes (payload of " +
                         std::to_string(bytes.size() - kHeaderSize) + " bytes, header says " +
                         std::to_string(size) + ")");
    }
    const std::uint8_t* payload = bytes.data() + kHeaderSize;
    if (crc32Of(payload, size) != checksum) {
        throw InputError(source + ": checksum mismatch (the file is corrupt)");
    }
    return {payload, size};
}

}  // namespace calligraphy
