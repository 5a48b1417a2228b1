// SPDX-License-Identifier: Apache-2.0
#include "io/opencv_codec.h"

#include <stdexcept>

#include <opencv2/imgcodecs.hpp>

#include "core/atomic_file.h"
#include "core/errors.h"
#include "io/image_header.h"

namespace calligraphy {

cv::Mat decodeImageFile(const std::filesystem::path& path, int flags) {
    const std::vector<std::uint8_t> bytes = readFileBytes(path);
    if (bytes.empty()) {
        throw InputError(path.string() + ": is empty (0 bytes), not an image");
    }
    // The format, size and truncation, before any decoder sees the bytes.
    const ImageHeader header = checkImageBeforeDecoding(bytes, path.string());
    cv::Mat decoded;
    try {
        decoded = cv::imdecode(bytes, flags);
    } catch (const cv::Exception&) {
        decoded.release();
    }
    if (decoded.empty()) {
        throw InputError(path.string() + ": is a damaged " + header.format +
                         " (its header reads, but OpenCV cannot decode the image)");
    }
    return decoded;
}

std::vector<std::uint8_t> encodePngBytes(const cv::Mat& image) {
    std::vector<std::uint8_t> png;
    if (!cv::imencode(".png", image, png)) {
        throw std::runtime_error("PNG encoding failed");
    }
    return png;
}

}  // namespace calligraphy
