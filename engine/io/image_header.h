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

/// The longest side the studio decodes: 65,535 pixels (JPEG's own largest), below every
/// decoder's limit (libpng's 1,000,000, OpenCV's 2²⁰), so that a valid but extremely long and
/// thin image is refused with its reason, never handed to a decoder that calls it damaged.
inline constexpr std::uint64_t kMaxImageSide = 65'535;

/// The most memory one decoded image may take: kMaxImagePixels of 8-bit colour with alpha
/// (160 MB). Counted from the header's channels and sample size before decoding, so that a
/// 16-bit RGBA image of 40 megapixels (320 MB decoded, gigabytes in conversion) is refused up
/// front.
inline constexpr std::uint64_t kMaxDecodedImageBytes = kMaxImagePixels * 4;

struct ImageHeader {
    const char* format;  ///< imageFormatName(): "PNG", "JPEG", "BMP", "TIFF", "PNM"
    std::uint64_t width = 0, height = 0;
    /// What the decoder makes of a pixel, at most: channels (1–4) of bytesPerSample (1, 2 for
    /// 16-bit samples; more for a TIFF's 32- or 64-bit ones).
    std::uint64_t channels = 4, bytesPerSample = 1;
};

/// The dimensions written in a PNG (IHDR), JPEG (the first SOFn frame header), BMP, TIFF (the
/// first directory) or PNM header; nullopt for other formats and for a header cut short or
/// without them.
std::optional<ImageHeader> readImageHeader(const std::uint8_t* data, std::size_t size);

/// What must hold before decoding outside image bytes, else InputError naming `source`: one of
/// the formats of io/image_format.h (by its signature); a header that gives the dimensions;
/// no zero dimension; at most kMaxImagePixels, no side over kMaxImageSide and at most
/// kMaxDecodedImageBytes decoded (each message gives the figures and the limit); and no image
/// whose data cannot be there: a PNG whose chunks end before IEND or whose image data is too
/// small for its size even at deflate's highest ratio; a JPEG with no end-of-image marker
/// after its scan (libjpeg would fill the missing part with grey and call it an image); a TIFF
/// whose strips or tiles are missing, fewer than its size needs, past the end of the file, or
/// too small for its size (io/raster_headers.h) — decoders allocate the whole image first.
/// Returns the header checked.
ImageHeader checkImageBeforeDecoding(const std::vector<std::uint8_t>& bytes,
                                     const std::string& source);

}  // namespace calligraphy
