// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace calligraphy {

/// The largest image the studio decodes: 40 megapixels (a 7,300 × 5,500 scan; one takes
/// 160 MB as floats). Checked from the file's header, before the decoder allocates anything.
inline constexpr std::uint64_t kMaxImagePixels = 40'000'000;

struct ImageHeader {
    const char* format;  ///< imageFormatName(): "PNG", "JPEG", "BMP", "TIFF", "PNM"
    std::uint64_t width = 0, height = 0;
};

/// The dimensions written in a PNG (IHDR), JPEG (the first SOFn frame header), BMP, TIFF (the
/// first directory) or PNM header; nullopt for other formats and for a header cut short or
/// without them.
std::optional<ImageHeader> readImageHeader(const std::uint8_t* data, std::size_t size);

/// What must hold before decoding outside image bytes, else InputError naming `source`: one of
/// the formats of io/image_format.h (by its signature); a header that gives the dimensions;
/// no zero dimension; at most kMaxImagePixels (the message gives the dimensions); and no PNG
/// or JPEG cut short (a PNG whose chunks end before IEND; a JPEG with no end-of-image marker
/// after its scan — libjpeg would fill the missing part with grey and call it an image).
/// Returns the header checked.
ImageHeader checkImageBeforeDecoding(const std::vector<std::uint8_t>& bytes,
                                     const std::string& source);

}  // namespace calligraphy
