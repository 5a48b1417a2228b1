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
    checkImageBeforeDecoding(bytes, path.string());  // size and truncation, before decoding
    cv::Mat decoded;
    try {
        decoded = cv::imdecode(bytes, flags);
    } catch (const cv::Exception&) {
        decoded.release();
    }
    if (decoded.empty()) {
        throw InputError(path.string() + ": is not an image OpenCV can decode (PNG, JPEG, …)");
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
