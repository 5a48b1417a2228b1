// SPDX-License-Identifier: Apache-2.0
#include "io/raster_headers.h"

#include <algorithm>

namespace calligraphy {

std::optional<ImageHeader> bmpHeader(const std::uint8_t* data, std::size_t size) {
    if (size < 26) {
        return std::nullopt;
    }
    const auto magnitude = [](std::uint32_t bits) {
        const auto v = static_cast<std::int32_t>(bits);
        return v < 0 ? std::uint64_t{0} - static_cast<std::uint64_t>(static_cast<std::int64_t>(v))
                     : static_cast<std::uint64_t>(v);
    };
    return ImageHeader{"BMP", magnitude(littleEndian32(data + 18)),
                       magnitude(littleEndian32(data + 22))};
}

namespace {

// A TIFF's integers in the byte order its first two bytes name ("II" little, "MM" big).
struct TiffBytes {
    const std::uint8_t* data;
    std::size_t size;
    bool little;

    std::uint64_t u16(std::size_t at) const {
        return little ? littleEndian16(data + at) : bigEndian16(data + at);
    }
    std::uint64_t u32(std::size_t at) const {
        return little ? littleEndian32(data + at) : bigEndian32(data + at);
    }
    std::uint64_t u64(std::size_t at) const {
        const std::uint64_t low = u32(at + (little ? 0 : 4));
        const std::uint64_t high = u32(at + (little ? 4 : 0));
        return (high << 32) | low;
    }
};

constexpr std::uint64_t kTiffShort = 3, kTiffLong = 4, kTiffLong8 = 16;
constexpr std::uint64_t kImageWidthTag = 256, kImageLengthTag = 257;

}  // namespace

std::optional<ImageHeader> tiffHeader(const std::uint8_t* data, std::size_t size) {
    if (size < 8) {
        return std::nullopt;
    }
    const TiffBytes tiff{data, size, data[0] == 'I'};
    const bool big = tiff.u16(2) == 43;
    if (big && size < 16) {
        return std::nullopt;
    }
    // Classic: a 4-byte directory offset, a 2-byte entry count, 12-byte entries whose value
    // field is 4 bytes. BigTIFF: 8, 8, 20 and 8.
    const std::uint64_t directory = big ? tiff.u64(8) : tiff.u32(4);
    const std::size_t countBytes = big ? 8 : 2, entryBytes = big ? 20 : 12;
    if (directory > size || size - directory < countBytes) {
        return std::nullopt;
    }
    const std::uint64_t entries = big ? tiff.u64(directory) : tiff.u16(directory);
    const std::size_t first = directory + countBytes;
    if (entries > (size - first) / entryBytes) {
        return std::nullopt;
    }
    std::optional<std::uint64_t> width, height;
    for (std::uint64_t i = 0; i < entries; ++i) {
        const std::size_t entry = first + i * entryBytes;
        const std::uint64_t tag = tiff.u16(entry), type = tiff.u16(entry + 2);
        const std::size_t value = entry + (big ? 12 : 8);
        std::optional<std::uint64_t> number;
        if (type == kTiffShort) {
            number = tiff.u16(value);
        } else if (type == kTiffLong) {
            number = tiff.u32(value);
        } else if (type == kTiffLong8 && big) {
            number = tiff.u64(value);
        }
        if (tag == kImageWidthTag) {
            width = number;
        } else if (tag == kImageLengthTag) {
            height = number;
        }
    }
    if (!width || !height) {
        return std::nullopt;
    }
    return ImageHeader{"TIFF", *width, *height};
}

namespace {

// The next decimal number of a PNM header from `at`, past white space and # comments (to the
// end of their line); saturates at 2⁴⁰ (beyond any limit) so a long run of digits cannot wrap.
std::optional<std::uint64_t> pnmNumber(const std::uint8_t* data, std::size_t size,
                                       std::size_t& at) {
    while (at < size && (isAsciiSpace(data[at]) || data[at] == '#')) {
        if (data[at] == '#') {
            while (at < size && data[at] != '\n' && data[at] != '\r') {
                ++at;
            }
        } else {
            ++at;
        }
    }
    if (at == size || data[at] < '0' || data[at] > '9') {
        return std::nullopt;
    }
    constexpr std::uint64_t kSaturated = std::uint64_t{1} << 40;
    std::uint64_t number = 0;
    for (; at < size && data[at] >= '0' && data[at] <= '9'; ++at) {
        number = std::min(kSaturated, number * 10 + (data[at] - '0'));
    }
    return number;
}

}  // namespace

std::optional<ImageHeader> pnmHeader(const std::uint8_t* data, std::size_t size) {
    std::size_t at = 2;
    const auto width = pnmNumber(data, size, at);
    const auto height = width ? pnmNumber(data, size, at) : std::nullopt;
    if (!height) {
        return std::nullopt;
    }
    return ImageHeader{"PNM", *width, *height};
}

}  // namespace calligraphy
