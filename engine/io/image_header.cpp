#include "io/image_header.h"

#include <cstring>

#include "core/errors.h"

namespace calligraphy {

namespace {

constexpr std::uint8_t kPngSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};

std::uint32_t bigEndian32(const std::uint8_t* p) {
    return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) |
           std::uint32_t{p[3]};
}
std::uint32_t bigEndian16(const std::uint8_t* p) {
    return (std::uint32_t{p[0]} << 8) | std::uint32_t{p[1]};
}
std::uint32_t littleEndian32(const std::uint8_t* p) {
    return std::uint32_t{p[0]} | (std::uint32_t{p[1]} << 8) | (std::uint32_t{p[2]} << 16) |
           (std::uint32_t{p[3]} << 24);
}

bool isPng(const std::uint8_t* data, std::size_t size) {
    return size >= 8 && std::memcmp(data, kPngSignature, 8) == 0;
}
bool isJpeg(const std::uint8_t* data, std::size_t size) {
    return size >= 3 && data[0] == 0xFF && data[1] == 0xD8 && data[2] == 0xFF;
}

// Walks the chunks (length, type, data, CRC); true when IEND is reached inside the bytes.
bool pngReachesIend(const std::uint8_t* data, std::size_t size) {
    std::size_t at = 8;
    while (size - at >= 12) {
        const std::uint64_t length = bigEndian32(data + at);
        if (std::memcmp(data + at + 4, "IEND", 4) == 0) {
            return true;
        }
        if (length > size - at - 12) {
            return false;
        }
        at += 12 + static_cast<std::size_t>(length);
    }
    return false;
}

struct JpegScan {
    std::optional<ImageHeader> frame;
    bool endMarker = false;  ///< an EOI (FF D9) after the start of scan
};

// Walks the marker segments up to the first start of scan (SOS), then looks for EOI in the
// entropy-coded data (where FF is always followed by 00 or a restart marker, so FF D9 is EOI).
JpegScan scanJpeg(const std::uint8_t* data, std::size_t size) {
    JpegScan scan;
    std::size_t at = 2;
    while (at + 4 <= size) {
        if (data[at] != 0xFF) {
            return scan;  // not a marker: corrupt
        }
        const std::uint8_t marker = data[at + 1];
        if (marker == 0xFF) {  // fill byte
            ++at;
            continue;
        }
        if (marker == 0xD8 || marker == 0x01 || (marker >= 0xD0 && marker <= 0xD7)) {
            at += 2;  // markers without a length
            continue;
        }
        if (marker == 0xD9) {
            return scan;  // EOI before any scan
        }
        const std::size_t length = bigEndian16(data + at + 2);
        if (length < 2 || length > size - at - 2) {
            return scan;  // a segment cut short
        }
        const bool startOfFrame =
            marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
        if (startOfFrame && !scan.frame && length >= 7) {
            scan.frame =
                ImageHeader{"JPEG", bigEndian16(data + at + 7), bigEndian16(data + at + 5)};
        }
        at += 2 + length;
        if (marker == 0xDA) {  // SOS: the entropy-coded data follows
            for (std::size_t i = at; i + 1 < size; ++i) {
                if (data[i] == 0xFF && data[i + 1] == 0xD9) {
                    scan.endMarker = true;
                    break;
                }
            }
            return scan;
        }
    }
    return scan;
}

}  // namespace

std::optional<ImageHeader> readImageHeader(const std::uint8_t* data, std::size_t size) {
    if (isPng(data, size)) {
        if (size < 24 || std::memcmp(data + 12, "IHDR", 4) != 0) {
            return std::nullopt;
        }
        return ImageHeader{"PNG", bigEndian32(data + 16), bigEndian32(data + 20)};
    }
    if (isJpeg(data, size)) {
        return scanJpeg(data, size).frame;
    }
    if (size >= 26 && data[0] == 'B' && data[1] == 'M') {
        const auto width = static_cast<std::int32_t>(littleEndian32(data + 18));
        const auto height = static_cast<std::int32_t>(littleEndian32(data + 22));
        // A negative height is a top-down bitmap.
        const auto magnitude = [](std::int32_t v) {
            return v < 0
                       ? std::uint64_t{0} - static_cast<std::uint64_t>(static_cast<std::int64_t>(v))
                       : static_cast<std::uint64_t>(v);
        };
        return ImageHeader{"BMP", magnitude(width), magnitude(height)};
    }
    return std::nullopt;
}

void checkImageBeforeDecoding(const std::vector<std::uint8_t>& bytes, const std::string& source) {
    const std::uint8_t* data = bytes.data();
    const std::size_t size = bytes.size();
    if (const auto header = readImageHeader(data, size)) {
        if (header->width == 0 || header->height == 0) {
            throw InputError(source + ": is a " + header->format + " of " +
                             std::to_string(header->width) + "×" + std::to_string(header->height) +
                             " pixels, which holds no image");
        }
        const std::uint64_t pixels = header->width * header->height;
        if (pixels > kMaxImagePixels) {
            throw InputError(
                source + ": is a " + header->format + " of " + std::to_string(header->width) + "×" +
                std::to_string(header->height) + " = " + std::to_string(pixels / 1000000) +
                " megapixels, more than the " + std::to_string(kMaxImagePixels / 1000000) +
                " this studio decodes; scale it down first");
        }
    }
    if (isPng(data, size) && !pngReachesIend(data, size)) {
        throw InputError(source + ": is a truncated or corrupt PNG (its chunks end before IEND)");
    }
    if (isJpeg(data, size) && !scanJpeg(data, size).endMarker) {
        throw InputError(source +
                         ": is a truncated or corrupt JPEG (no end-of-image marker after "
                         "its scan)");
    }
}

}  // namespace calligraphy
