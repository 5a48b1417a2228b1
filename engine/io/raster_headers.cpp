// SPDX-License-Identifier: Apache-2.0
#include "io/raster_headers.h"

#include <algorithm>
#include <utility>
#include <vector>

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
    // 32 bits a pixel may carry alpha; everything else decodes as BGR.
    const bool alpha = size >= 30 && littleEndian16(data + 28) == 32;
    return ImageHeader{"BMP", magnitude(littleEndian32(data + 18)),
                       magnitude(littleEndian32(data + 22)), alpha ? 4u : 3u, 1};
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
constexpr std::uint64_t kImageWidthTag = 256, kImageLengthTag = 257, kBitsPerSampleTag = 258,
                        kCompressionTag = 259, kStripOffsetsTag = 273, kSamplesPerPixelTag = 277,
                        kRowsPerStripTag = 278, kStripByteCountsTag = 279,
                        kPlanarConfigurationTag = 284, kTileWidthTag = 322, kTileLengthTag = 323,
                        kTileOffsetsTag = 324, kTileByteCountsTag = 325;

struct TiffEntry {
    std::uint64_t type = 0, count = 0;
    std::size_t field = 0;  ///< where its value (or its values' offset) is written
};

// The first image file directory: its entries by tag (classic TIFF: a 4-byte directory offset,
// a 2-byte entry count, 12-byte entries whose value field is 4 bytes; BigTIFF: 8, 8, 20, 8).
class TiffDirectory {
  public:
    static std::optional<TiffDirectory> first(const std::uint8_t* data, std::size_t size) {
        if (size < 8) {
            return std::nullopt;
        }
        TiffDirectory d{TiffBytes{data, size, data[0] == 'I'}};
        d.big_ = d.tiff_.u16(2) == 43;
        if (d.big_ && size < 16) {
            return std::nullopt;
        }
        const std::uint64_t directory = d.big_ ? d.tiff_.u64(8) : d.tiff_.u32(4);
        const std::size_t countBytes = d.big_ ? 8 : 2, entryBytes = d.big_ ? 20 : 12;
        if (directory > size || size - directory < countBytes) {
            return std::nullopt;
        }
        const std::uint64_t entries = d.big_ ? d.tiff_.u64(directory) : d.tiff_.u16(directory);
        const std::size_t first = directory + countBytes;
        if (entries > (size - first) / entryBytes) {
            return std::nullopt;
        }
        for (std::uint64_t i = 0; i < entries; ++i) {
            const std::size_t entry = first + i * entryBytes;
            const std::uint64_t tag = d.tiff_.u16(entry);
            if (d.entries_.size() < kKeptEntries && !d.find(tag)) {
                d.entries_.push_back({tag,
                                      {d.tiff_.u16(entry + 2),
                                       d.big_ ? d.tiff_.u64(entry + 4) : d.tiff_.u32(entry + 4),
                                       entry + (d.big_ ? 12 : 8)}});
            }
        }
        return d;
    }

    bool has(std::uint64_t tag) const { return find(tag) != nullptr; }
    std::uint64_t count(std::uint64_t tag) const {
        const TiffEntry* entry = find(tag);
        return entry ? entry->count : 0;
    }
    /// Value `i` of a SHORT, LONG or (BigTIFF) LONG8 entry, inline or at its offset; nullopt
    /// when absent, of another type or outside the file.
    std::optional<std::uint64_t> value(std::uint64_t tag, std::uint64_t i = 0) const {
        const TiffEntry* entry = find(tag);
        if (!entry || i >= entry->count) {
            return std::nullopt;
        }
        const std::uint64_t width = typeBytes(entry->type);
        if (width == 0) {
            return std::nullopt;
        }
        const std::uint64_t inlineBytes = big_ ? 8 : 4;
        std::uint64_t at = entry->field;
        if (entry->count > inlineBytes / width) {
            at = big_ ? tiff_.u64(entry->field) : tiff_.u32(entry->field);
        }
        if (at > tiff_.size || (tiff_.size - at) / width <= i) {
            return std::nullopt;
        }
        at += i * width;
        return width == 2 ? tiff_.u16(at) : width == 4 ? tiff_.u32(at) : tiff_.u64(at);
    }

  private:
    explicit TiffDirectory(TiffBytes tiff) : tiff_(tiff) {}
    // Far more than any image needs (baseline TIFF has 36 tags): bounds a hostile directory.
    static constexpr std::size_t kKeptEntries = 256;

    std::uint64_t typeBytes(std::uint64_t type) const {
        return type == kTiffShort ? 2 : type == kTiffLong ? 4 : type == kTiffLong8 && big_ ? 8 : 0;
    }
    const TiffEntry* find(std::uint64_t tag) const {
        for (const auto& [t, entry] : entries_) {
            if (t == tag) {
                return &entry;
            }
        }
        return nullptr;
    }

    TiffBytes tiff_;
    bool big_ = false;
    std::vector<std::pair<std::uint64_t, TiffEntry>> entries_;
};

std::uint64_t ceilDiv(std::uint64_t a, std::uint64_t b) {
    return a / b + (a % b != 0 ? 1 : 0);
}

// LZW's, Deflate's and PackBits' highest expansion is below 2,600:1 (Deflate's 1,032:1); a
// file whose compressed data would need more holds less than its header says.
constexpr std::uint64_t kMaxTiffCompressionRatio = 4096;

bool ratioBounded(std::uint64_t compression) {
    return compression == 5 || compression == 8 || compression == 32946 || compression == 32773;
}

}  // namespace

std::optional<ImageHeader> tiffHeader(const std::uint8_t* data, std::size_t size) {
    const auto directory = TiffDirectory::first(data, size);
    if (!directory) {
        return std::nullopt;
    }
    const auto width = directory->value(kImageWidthTag);
    const auto height = directory->value(kImageLengthTag);
    if (!width || !height) {
        return std::nullopt;
    }
    // Defaults as TIFF 6.0 gives them: one sample of one bit.
    const std::uint64_t samples = directory->value(kSamplesPerPixelTag).value_or(1);
    const std::uint64_t bits = directory->value(kBitsPerSampleTag).value_or(1);
    return ImageHeader{"TIFF", *width, *height, std::clamp<std::uint64_t>(samples, 1, 4),
                       std::clamp<std::uint64_t>(ceilDiv(bits, 8), 1, 8)};
}

std::optional<std::string> tiffDataProblem(const std::uint8_t* data, std::size_t size,
                                           const ImageHeader& header) {
    const auto directory = TiffDirectory::first(data, size);
    if (!directory) {
        return "its first directory does not read";
    }
    const bool tiled = directory->has(kTileOffsetsTag);
    const std::uint64_t offsetsTag = tiled ? kTileOffsetsTag : kStripOffsetsTag;
    const std::uint64_t countsTag = tiled ? kTileByteCountsTag : kStripByteCountsTag;
    const char* piece = tiled ? "tile" : "strip";
    if (!directory->has(offsetsTag) || !directory->has(countsTag)) {
        return std::string("it has no ") + piece + " offsets or byte counts: no image data";
    }
    const std::uint64_t samples = directory->value(kSamplesPerPixelTag).value_or(1);
    const std::uint64_t bits = directory->value(kBitsPerSampleTag).value_or(1);
    if (samples == 0 || bits == 0 || samples > 65535 || bits > 64) {
        return "it gives " + std::to_string(samples) + " samples of " + std::to_string(bits) +
               " bits a pixel";
    }
    const std::uint64_t planes =
        directory->value(kPlanarConfigurationTag).value_or(1) == 2 ? samples : 1;
    std::uint64_t needed = 0;
    if (tiled) {
        const std::uint64_t tileWidth = directory->value(kTileWidthTag).value_or(0);
        const std::uint64_t tileLength = directory->value(kTileLengthTag).value_or(0);
        if (tileWidth == 0 || tileLength == 0) {
            return std::string("its tiles have no size");
        }
        needed = ceilDiv(header.width, tileWidth) * ceilDiv(header.height, tileLength) * planes;
    } else {
        const std::uint64_t rows = std::clamp<std::uint64_t>(
            directory->value(kRowsPerStripTag).value_or(header.height), 1, header.height);
        needed = ceilDiv(header.height, rows) * planes;
    }
    const std::string pieces = std::string(piece) + "s";
    if (directory->count(offsetsTag) < needed || directory->count(countsTag) < needed) {
        return "it lists " + std::to_string(directory->count(offsetsTag)) + " " + pieces + ", a " +
               std::to_string(header.width) + "×" + std::to_string(header.height) +
               " image needs " + std::to_string(needed);
    }
    std::uint64_t stored = 0;
    for (std::uint64_t i = 0; i < needed; ++i) {
        const auto offset = directory->value(offsetsTag, i);
        const auto bytes = directory->value(countsTag, i);
        if (!offset || !bytes) {
            return "its " + pieces + "' offsets or byte counts lie past the end of the file";
        }
        if (*offset > size || *bytes > size - *offset) {
            return std::string("its ") + piece + " " + std::to_string(i + 1) +
                   " lies past the end of the file (" + std::to_string(size) + " bytes)";
        }
        stored += *bytes;
    }
    // Sides ≤ kMaxImageSide, samples ≤ 2¹⁶, bits ≤ 64 (checked before): no product overflows.
    const std::uint64_t raw = ceilDiv(header.width * samples * bits, 8) * header.height;
    const std::uint64_t compression = directory->value(kCompressionTag).value_or(1);
    const std::string holds = "its " + pieces + " hold " + std::to_string(stored) + " bytes";
    if (compression == 1 && stored < raw) {
        return holds + " of the " + std::to_string(raw) + " its uncompressed " +
               std::to_string(header.width) + "×" + std::to_string(header.height) + " pixels need";
    }
    if (ratioBounded(compression) && stored < raw / kMaxTiffCompressionRatio) {
        return holds + ", too few for " + std::to_string(raw) +
               " bytes of pixels even at 4096:1 compression";
    }
    return std::nullopt;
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
    // P1/P4 bitmaps and P2/P5 grey are one channel, P3/P6 three; a maximum over 255, 16 bits.
    const bool colour = data[1] == '3' || data[1] == '6';
    const bool bitmap = data[1] == '1' || data[1] == '4';
    const auto maximum = bitmap ? std::nullopt : pnmNumber(data, size, at);
    return ImageHeader{"PNM", *width, *height, colour ? 3u : 1u,
                       maximum && *maximum > 255 ? 2u : 1u};
}

}  // namespace calligraphy
