#include "io/color_image_file.h"

#include <stdexcept>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/atomic_file.h"
#include "core/errors.h"
#include "io/image_header.h"

namespace calligraphy {

std::vector<std::uint8_t> encodeColorPng(const ColorImage& image) {
    if (image.empty()) {
        throw std::invalid_argument("encodeColorPng: empty image");
    }
    // OpenCV has no const Mat view; it only reads through this one.
    const cv::Mat rgb(image.height, image.width, CV_8UC3,
                      const_cast<std::uint8_t*>(image.pixels.data()));
    cv::Mat bgr;
    cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
    std::vector<std::uint8_t> png;
    if (!cv::imencode(".png", bgr, png)) {
        throw std::runtime_error("PNG encoding failed");
    }
    return png;
}

void writeColorPngFile(const ColorImage& image, const std::filesystem::path& path) {
    writeFileAtomically(path, encodeColorPng(image));
}

ColorImage readColorImageFile(const std::filesystem::path& path) {
    const std::vector<std::uint8_t> bytes = readFileBytes(path);
    if (bytes.empty()) {
        throw InputError(path.string() + ": is empty (0 bytes), not an image");
    }
    checkImageBeforeDecoding(bytes, path.string());  // size and truncation, before decoding
    cv::Mat decoded;
    try {
        decoded = cv::imdecode(bytes, cv::IMREAD_COLOR);
    } catch (const cv::Exception&) {
        decoded.release();
    }
    if (decoded.empty()) {
        throw InputError(path.string() + ": is not an image OpenCV can decode (PNG, JPEG, …)");
    }
    ColorImage image(decoded.cols, decoded.rows);
    cv::Mat target(image.height, image.width, CV_8UC3, image.pixels.data());
    cv::cvtColor(decoded, target, cv::COLOR_BGR2RGB);
    return image;
}

}  // namespace calligraphy
