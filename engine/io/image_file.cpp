// SPDX-License-Identifier: Apache-2.0
#include "io/image_file.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/opencv_image.h"
#include "io/opencv_codec.h"

namespace calligraphy {

GrayImage readGrayImageFile(const std::filesystem::path& path) {
    const cv::Mat decoded = decodeImageFile(path, cv::IMREAD_UNCHANGED);
    cv::Mat scaled;
    const double depthScale = decoded.depth() == CV_16U  ? 1.0 / 65535.0
                              : decoded.depth() == CV_8U ? 1.0 / 255.0
                                                         : 1.0;
    decoded.convertTo(scaled, CV_32F, depthScale);
    cv::Mat grey;
    switch (scaled.channels()) {
        case 1:
            grey = scaled;
            break;
        case 3:
            cv::cvtColor(scaled, grey, cv::COLOR_BGR2GRAY);
            break;
        case 4: {
            std::vector<cv::Mat> channels;
            cv::split(scaled, channels);
            cv::Mat colour;
            cv::merge(std::vector<cv::Mat>{channels[0], channels[1], channels[2]}, colour);
            cv::cvtColor(colour, grey, cv::COLOR_BGR2GRAY);
            // Over white: value = alpha * grey + (1 - alpha).
            grey = grey.mul(channels[3]) + (1.0f - channels[3]);
            break;
        }
        default:
            throw InputError(path.string() + ": has " + std::to_string(scaled.channels()) +
                             " channels; expected grey, colour or colour with alpha");
    }
    GrayImage image(grey.cols, grey.rows);
    cv::Mat target = asMat(image);
    grey.copyTo(target);
    cv::min(target, 1.0, target);
    cv::max(target, 0.0, target);
    return image;
}

std::vector<std::uint8_t> encodePng(const GrayImage& image) {
    cv::Mat bytes;
    asMat(image).convertTo(bytes, CV_8U, 255.0);
    return encodePngBytes(bytes);
}

void writePngFile(const GrayImage& image, const std::filesystem::path& path) {
    writeFileAtomically(path, encodePng(image));
}

}  // namespace calligraphy
