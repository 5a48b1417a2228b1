// SPDX-License-Identifier: Apache-2.0
#include "io/image_header.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "core/errors.h"
#include "io/image_format.h"
#include "io/raster_headers.h"

namespace calligraphy {

namespace {

// Whole megapixels, as "%.0f" writes them (no integer type holds every claim).
std::string formatMegapixels(double megapixels) {
    char text[64];
    std::snprintf(text, sizeof text, "%.0f", std::floor(megapixels));
    return text;
}

struct PngChunks {
    bool reachesIend = false;
    std::uint64_t imageData = 0;  ///< the IDAT chunks' bytes before IEND
};

// Walks the chunks (length, type, data, CRC) to IEND, adding up the image data.
PngChunks walkPng(const std::uint8_t* data, std::size_t size) {
    PngChunks chunks;
    std::size_t at = 8;
    while (size - at >= 12) {
        const std::uint64_t length = bigEndian32(data + at);
        if (std::memcmp(data + at + 4, "IEND", 4) == 0) {
            chunks.reachesIend = true;
            return chunks;
        }
        if (length > size - at - 12) {
            return chunks;
        }
        if (std::memcmp(data + at + 4, "IDAT", 4) == 0) {
            chunks.imageData += length;
        }
        at += 12 + static_cast<std::size_t>(length);
    }
    return chunks;
}

// Deflate's highest ratio: a 258-byte match in one bit or so.
constexpr std::uint64_t kMaxDeflateRatio = 1032;

// The bytes of filtered rows a PNG of `header` holds at the least (each row's filter byte and
// Adam7's extra rows only add to it): its samples in the file, as IHDR gives them.
std::uint64_t pngRowBytes(const std::uint8_t* data, const ImageHeader& header) {
    const std::uint64_t bits = data[24];
    const std::uint8_t colour = data[25];
    const std::uint64_t samples = colour == 2 ? 3 : colour == 4 ? 2 : colour == 6 ? 4 : 1;
    return (header.width * samples * bits + 7) / 8 * header.height;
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
        if (startOfFrame && !scan.frame && length >= 8) {
            // Precision (8 or 12 bits), height, width, components (1 grey, 3 colour, 4 CMYK).
            scan.frame = ImageHeader{"JPEG", bigEndian16(data + at + 7), bigEndian16(data + at + 5),
                                     std::clamp<std::uint64_t>(data[at + 9], 1, 4),
                                     data[at + 4] > 8 ? 2u : 1u};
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
    const auto format = sniffImageFormat(data, size);
    if (!format) {
        return std::nullopt;
    }
    switch (*format) {
        case ImageFormat::Png:
            if (size < 26 || std::memcmp(data + 12, "IHDR", 4) != 0) {
                return std::nullopt;
            }
            // Decoded: grey is one channel, colour three; grey with alpha, colour with alpha
            // and a palette (which may carry transparency) four; 16-bit samples stay 16-bit.
            return ImageHeader{"PNG", bigEndian32(data + 16), bigEndian32(data + 20),
                               data[25] == 0   ? 1u
                               : data[25] == 2 ? 3u
                                               : 4u,
                               data[24] == 16 ? 2u : 1u};
        case ImageFormat::Jpeg:
            return scanJpeg(data, size).frame;
        case ImageFormat::Bmp:
            return bmpHeader(data, size);
        case ImageFormat::Tiff:
            return tiffHeader(data, size);
        case ImageFormat::Pnm:
            return pnmHeader(data, size);
    }
    return std::nullopt;
}

ImageHeader checkImageBeforeDecoding(const std::vector<std::uint8_t>& bytes,
                                     const std::string& source) {
    const std::uint8_t* data = bytes.data();
    const std::size_t size = bytes.size();
    const auto format = sniffImageFormat(data, size);
    if (!format) {
        throw InputError(source + ": is not an image this studio reads (" + kReadableImageFormats +
                         ", told by the file's first bytes)");
    }
    const std::string name = imageFormatName(*format);
    const auto header = readImageHeader(data, size);
    if (!header) {
        throw InputError(source + ": is a truncated or corrupt " + name +
                         " (its header does not give the image's width and height)");
    }
    const std::string dimensions =
        std::to_string(header->width) + "×" + std::to_string(header->height);
    if (header->width == 0 || header->height == 0) {
        throw InputError(source + ": is a " + name + " of " + dimensions +
                         " pixels, which holds no image");
    }
    if (header->width > kMaxImagePixels / header->height) {
        // In floating point: a TIFF or PNM may claim more than 2⁶⁴ pixels.
        const double megapixels =
            static_cast<double>(header->width) * static_cast<double>(header->height) / 1e6;
        throw InputError(source + ": is a " + name + " of " + dimensions + " = " +
                         formatMegapixels(megapixels) + " megapixels, more than the " +
                         std::to_string(kMaxImagePixels / 1000000) +
                         " this studio decodes; scale it down first");
    }
    if (std::max(header->width, header->height) > kMaxImageSide) {
        throw InputError(source + ": is a " + name + " of " + dimensions +
                         " pixels, too long and thin: a side may be at most " +
                         std::to_string(kMaxImageSide) + " pixels; crop or scale it first");
    }
    const std::uint64_t decoded =
        header->width * header->height * header->channels * header->bytesPerSample;
    if (decoded > kMaxDecodedImageBytes) {
        throw InputError(source + ": is a " + name + " of " + dimensions + " pixels with " +
                         std::to_string(header->channels) + " channels of " +
                         std::to_string(8 * header->bytesPerSample) + " bits, " +
                         std::to_string(decoded / 1000000) + " MB decoded, more than the " +
                         std::to_string(kMaxDecodedImageBytes / 1000000) + " MB (" +
                         std::to_string(kMaxImagePixels / 1000000) +
                         " megapixels of 8-bit colour with alpha) this studio decodes; save "
                         "it with 8 bits a sample or scale it down first");
    }
    if (*format == ImageFormat::Png) {
        const PngChunks chunks = walkPng(data, size);
        if (!chunks.reachesIend) {
            throw InputError(source +
                             ": is a truncated or corrupt PNG (its chunks end before IEND)");
        }
        const std::uint64_t rows = pngRowBytes(data, *header);
        if (chunks.imageData < rows / kMaxDeflateRatio) {
            throw InputError(source + ": is a truncated or corrupt PNG (" +
                             std::to_string(chunks.imageData) + " bytes of image data cannot " +
                             "hold " + dimensions + " pixels, " + std::to_string(rows) +
                             " bytes, even at deflate's highest ratio)");
        }
    }
    if (*format == ImageFormat::Jpeg && !scanJpeg(data, size).endMarker) {
        throw InputError(source +
                         ": is a truncated or corrupt JPEG (no end-of-image marker after "
                         "its scan)");
    }
    if (*format == ImageFormat::Tiff) {
        if (const auto problem = tiffDataProblem(data, size, *header)) {
            throw InputError(source + ": is a truncated or corrupt TIFF (" + *problem + ")");
        }
    }
    return *header;
}

}  // namespace calligraphy
