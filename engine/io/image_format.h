// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>

namespace calligraphy {

/// The image formats the studio decodes. OpenCV picks a decoder by the file's first bytes and
/// Debian's build holds more than these (DICOM through GDCM, OpenEXR, JPEG 2000, Radiance,
/// Sun raster, …); those are refused before decoding because they are not what a user feeds a
/// calligraphy studio and some abort the process on a damaged file (GDCM asserts on a
/// 132-byte "DICM" header) rather than report an error.
enum class ImageFormat { Png, Jpeg, Bmp, Tiff, Pnm };

/// The format named by the signature at the start of `data` (the same test OpenCV's decoder
/// applies, so the decoder chosen is that format's); nullopt for every other file.
std::optional<ImageFormat> sniffImageFormat(const std::uint8_t* data, std::size_t size);

/// "PNG", "JPEG", "BMP", "TIFF", "PNM".
const char* imageFormatName(ImageFormat format);

/// The list users read in messages: "PNG, JPEG, BMP, TIFF or PNM (PBM/PGM/PPM)".
inline constexpr const char* kReadableImageFormats = "PNG, JPEG, BMP, TIFF or PNM (PBM/PGM/PPM)";

}  // namespace calligraphy
