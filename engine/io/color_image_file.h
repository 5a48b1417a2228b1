// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "core/color_image.h"

namespace calligraphy {

/// Encodes as an 8-bit RGB PNG.
std::vector<std::uint8_t> encodeColorPng(const ColorImage& image);

/// Writes an 8-bit RGB PNG atomically (temporary file + rename); InputError naming the path
/// when it cannot be written.
void writeColorPngFile(const ColorImage& image, const std::filesystem::path& path);

/// Reads a PNG, JPEG, BMP, TIFF or PNM as RGB (grey is expanded, alpha dropped); InputError
/// naming the path when it is missing, empty, not one of those or damaged (io/image_header.h).
ColorImage readColorImageFile(const std::filesystem::path& path);

}  // namespace calligraphy
