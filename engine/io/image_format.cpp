// SPDX-License-Identifier: Apache-2.0
#include "io/image_format.h"

#include <cstring>

#include "io/raster_headers.h"

namespace calligraphy {

namespace {

bool startsWith(const std::uint8_t* data, std::size_t size, const char* signature,
                std::size_t length) {
    return size >= length && std::memcmp(data, signature, length) == 0;
}

}  // namespace

std::optional<ImageFormat> sniffImageFormat(const std::uint8_t* data, std::size_t size) {
    if (startsWith(data, size, "\x89PNG\r\n\x1a\n", 8)) {
        return ImageFormat::Png;
    }
    if (startsWith(data, size, "\xFF\xD8\xFF", 3)) {
        return ImageFormat::Jpeg;
    }
    if (startsWith(data, size, "BM", 2)) {
        return ImageFormat::Bmp;
    }
    // Classic TIFF (42) and BigTIFF (43), little- and big-endian.
    if (startsWith(data, size, "II\x2A\x00", 4) || startsWith(data, size, "MM\x00\x2A", 4) ||
        startsWith(data, size, "II\x2B\x00", 4) || startsWith(data, size, "MM\x00\x2B", 4)) {
        return ImageFormat::Tiff;
    }
    // P1…P6 (bitmap, grey, colour; text or binary), then white space.
    if (size >= 3 && data[0] == 'P' && data[1] >= '1' && data[1] <= '6' && isAsciiSpace(data[2])) {
        return ImageFormat::Pnm;
    }
    return std::nullopt;
}

const char* imageFormatName(ImageFormat format) {
    switch (format) {
        case ImageFormat::Png:
            return "PNG";
        case ImageFormat::Jpeg:
            return "JPEG";
        case ImageFormat::Bmp:
            return "BMP";
        case ImageFormat::Tiff:
            return "TIFF";
        case ImageFormat::Pnm:
            return "PNM";
    }
    return "?";
}

}  // namespace calligraphy
