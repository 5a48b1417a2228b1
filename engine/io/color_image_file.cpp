// SPDX-License-Identifier: Apache-2.0
#include "io/color_image_file.h"

#include <stdexcept>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/atomic_file.h"
#include "io/opencv_codec.h"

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
    return encodePngBytes(bgr);
}

void writeColorPngFile(const ColorImage& image, const std::filesystem::path& path) {
    writeFileAtomically(path, encodeColorPng(image));
}

ColorImage readColorImageFile(const std::filesystem::path& path) {
    const cv::Mat decoded = decodeImageFile(path, cv::IMREAD_COLOR);
    ColorImage image(decoded.cols, decoded.rows);
    cv::Mat target(image.height, image.width, CV_8UC3, image.pixels.data());
    cv::cvtColor(decoded, target, cv::COLOR_BGR2RGB);
    return image;
}

}  // namespace calligraphy
