// SPDX-License-Identifier: Apache-2.0
#pragma once

// Private to io/ (not installed: it speaks OpenCV): the one decoder and the one PNG encoder
// behind the grey and the colour image files.

#include <cstdint>
#include <filesystem>
#include <vector>

#include <opencv2/core.hpp>

namespace calligraphy {

/// The file's image as OpenCV decodes it with `flags` (cv::IMREAD_*), once
/// checkImageBeforeDecoding() has passed it. InputError naming the file when it is missing,
/// empty, refused by that check, or damaged past what the decoder reads.
cv::Mat decodeImageFile(const std::filesystem::path& path, int flags);

/// `image` (8-bit grey or BGR) as PNG bytes; std::runtime_error if OpenCV cannot encode it.
std::vector<std::uint8_t> encodePngBytes(const cv::Mat& image);

}  // namespace calligraphy
