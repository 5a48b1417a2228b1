// SPDX-License-Identifier: Apache-2.0
#pragma once

// Private to the engine's .cpp files: views a GrayImage as an OpenCV matrix without copying.
// OpenCV never appears in a public header.

#include <opencv2/core.hpp>

#include "core/gray_image.h"

namespace calligraphy {

inline cv::Mat asMat(GrayImage& image) {
    return cv::Mat(image.height, image.width, CV_32FC1, image.pixels.data());
}

inline cv::Mat asMat(const GrayImage& image) {
    // OpenCV has no const Mat view; callers only read through it.
    return cv::Mat(image.height, image.width, CV_32FC1, const_cast<float*>(image.pixels.data()));
}

}  // namespace calligraphy
