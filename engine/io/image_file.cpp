// SPDX-License-Identifier: Apache-2.0
#include "io/image_file.h"

#include <algorithm>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/opencv_image.h"
#include "io/opencv_codec.h"

namespace calligraphy {

namespace {

// Rows converted at a time: the float copies of a band stay a few MB, where the whole image's
// (four float channels, split, merged) took gigabytes for a large colour image.
constexpr int kBandRows = 256;

// One band of the decoded image as grey in [0, 1] (1 = white) into `target`, the same rows of
// the result: every step is per pixel, so bands give the whole image's values exactly.
void greyBand(const cv::Mat& decoded, double depthScale, cv::Mat target,
              const std::filesystem::path& path) {
    cv::Mat scaled;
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
    grey.copyTo(target);
    cv::min(target, 1.0, target);
    cv::max(target, 0.0, target);
}

}  // namespace

GrayImage readGrayImageFile(const std::filesystem::path& path) {
    const cv::Mat decoded = decodeImageFile(path, cv::IMREAD_UNCHANGED);
    // Samples to [0, 1] by their full scale: 8- and 16-bit unsigned; floating point as it is.
    // Any other depth (a TIFF's signed or 32-bit integer samples) has no full scale to read.
    double depthScale = 1.0;
    switch (decoded.depth()) {
        case CV_8U:
            depthScale = 1.0 / 255.0;
            break;
        case CV_16U:
            depthScale = 1.0 / 65535.0;
            break;
        case CV_32F:
        case CV_64F:
            break;
        default:
            throw InputError(path.string() +
                             ": has signed or 32-bit integer samples; save it with 8 or 16 "
                             "bits a sample");
    }
    GrayImage image(decoded.cols, decoded.rows);
    const cv::Mat target = asMat(image);
    for (int row = 0; row < decoded.rows; row += kBandRows) {
        const cv::Range rows(row, std::min(decoded.rows, row + kBandRows));
        greyBand(decoded.rowRange(rows), depthScale, target.rowRange(rows), path);
    }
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
