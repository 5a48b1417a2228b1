// SPDX-License-Identifier: Apache-2.0
#pragma once

// The dimensions in the headers of the formats besides PNG and JPEG (whose readers also walk
// the file for truncation, in image_header.cpp), and the byte readers they share.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "io/image_header.h"

namespace calligraphy {

inline std::uint32_t bigEndian16(const std::uint8_t* p) {
    return (std::uint32_t{p[0]} << 8) | std::uint32_t{p[1]};
}
inline std::uint32_t bigEndian32(const std::uint8_t* p) {
    return (bigEndian16(p) << 16) | bigEndian16(p + 2);
}
inline std::uint32_t littleEndian16(const std::uint8_t* p) {
    return std::uint32_t{p[0]} | (std::uint32_t{p[1]} << 8);
}
inline std::uint32_t littleEndian32(const std::uint8_t* p) {
    return littleEndian16(p) | (littleEndian16(p + 2) << 16);
}
/// The white space of the C locale's isspace(), which PNM headers (and OpenCV's test of their
/// signature) use.
inline bool isAsciiSpace(std::uint8_t c) {
    return c == ' ' || c == '\t' || c == '\n' || c == '\v' || c == '\f' || c == '\r';
}

/// BITMAPINFOHEADER's width and height (a negative height is a top-down bitmap, its magnitude
/// the rows); nullopt when the bytes stop before them.
std::optional<ImageHeader> bmpHeader(const std::uint8_t* data, std::size_t size);

/// ImageWidth (tag 256) and ImageLength (257) of the first image file directory, the page
/// OpenCV decodes, in classic TIFF or BigTIFF; nullopt when the directory lies outside the
/// bytes or lacks either tag.
std::optional<ImageHeader> tiffHeader(const std::uint8_t* data, std::size_t size);

/// Why the first directory's pixel data cannot hold its image, or nullopt when it can (a
/// valid TIFF): no strip or tile offsets, fewer strips or tiles than the size needs, one lying
/// past the end of the file, or fewer bytes than the image needs (uncompressed) or than
/// LZW, Deflate or PackBits could expand to it (at most 4,096:1). `header` is tiffHeader's.
std::optional<std::string> tiffDataProblem(const std::uint8_t* data, std::size_t size,
                                           const ImageHeader& header);

/// The width and height after the magic of a PBM/PGM/PPM (white space and # comments between
/// them); nullopt when they are not both there as decimal numbers.
std::optional<ImageHeader> pnmHeader(const std::uint8_t* data, std::size_t size);

}  // namespace calligraphy
