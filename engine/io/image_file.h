// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "core/gray_image.h"

namespace calligraphy {

/// Reads a PNG, JPEG, BMP, TIFF or PNM (PBM/PGM/PPM) as greyscale in [0, 1],
/// 1 = white. Colour is converted by luminance; transparency is composited over white (a
/// stroke drawn on a transparent layer is dark ink on paper). Throws InputError naming the
/// path when the file is missing, empty, not one of those formats, larger than
/// kMaxImagePixels or damaged (io/image_header.h).
GrayImage readGrayImageFile(const std::filesystem::path& path);

/// Encodes as an 8-bit greyscale PNG.
std::vector<std::uint8_t> encodePng(const GrayImage& image);

/// Writes an 8-bit greyscale PNG atomically (temporary file + rename).
void writePngFile(const GrayImage& image, const std::filesystem::path& path);

}  // namespace calligraphy
