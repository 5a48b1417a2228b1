// SPDX-License-Identifier: Apache-2.0
#include "strokes/normalization.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <opencv2/imgproc.hpp>

#include "core/errors.h"
#include "core/opencv_image.h"

namespace calligraphy {

namespace {
// The engine parallelises across images with its own pool (core/parallel.h); OpenCV's threads
// inside a single small resize would only contend with it (the learner writes and normalises
// a thousand strokes per generation in parallel). Set once, before any OpenCV call here.
[[maybe_unused]] const bool kOpenCvSingleThreaded = (cv::setNumThreads(1), true);
}  // namespace

GrayImage normalizeInkImage(const GrayImage& ink, const NormalizationSpec& spec) {
    if (spec.frameSize <= 0 || spec.longerSide <= 0 || spec.longerSide > spec.frameSize) {
        throw InputError("normalisation: longer side " + std::to_string(spec.longerSide) +
                         " must be in [1, frame size " + std::to_string(spec.frameSize) + "]");
    }
    const cv::Mat source = asMat(ink);
    cv::Mat mask;
    cv::compare(source, spec.inkThreshold, mask, cv::CMP_GT);
    const cv::Rect box = cv::boundingRect(mask);
    if (box.area() == 0) {
        throw InputError("image has no ink: it is blank (all background)");
    }
    const int longer = std::max(box.width, box.height);
    const double scale = static_cast<double>(spec.longerSide) / longer;
    const int width =
        std::clamp(static_cast<int>(std::lround(box.width * scale)), 1, spec.longerSide);
    const int height =
        std::clamp(static_cast<int>(std::lround(box.height * scale)), 1, spec.longerSide);
    cv::Mat scaled;
    // Area averaging when shrinking keeps thin strokes from aliasing away; bilinear when a tiny
    // picture has to grow.
    cv::resize(source(box), scaled, cv::Size(width, height), 0, 0,
               scale < 1 ? cv::INTER_AREA : cv::INTER_LINEAR);
    GrayImage frame(spec.frameSize, spec.frameSize, 0.0f);
    cv::Mat target = asMat(frame);
    const int left = (spec.frameSize - width) / 2, top = (spec.frameSize - height) / 2;
    scaled.copyTo(target(cv::Rect(left, top, width, height)));
    cv::min(target, 1.0, target);
    cv::max(target, 0.0, target);
    return frame;
}

namespace {

// The paper or board behind the stroke, as a plane a + b·x + c·y fitted by least squares to
// a band along the four edges (the background touches them; the stroke should not). A plane
// absorbs the even lighting gradient of a photo; a constant would leave one side looking inked.
struct BackgroundPlane {
    double a = 0, b = 0, c = 0;
    float at(int x, int y) const { return static_cast<float>(a + b * x + c * y); }
};

BackgroundPlane fitBorderPlane(const cv::Mat& image) {
    const int band = std::max(1, std::min(image.rows, image.cols) / 50);
    cv::Matx33d normal = cv::Matx33d::zeros();
    cv::Vec3d rhs(0, 0, 0);
    for (int y = 0; y < image.rows; ++y) {
        const float* row = image.ptr<float>(y);
        const bool edgeRow = y < band || y >= image.rows - band;
        for (int x = 0; x < image.cols; ++x) {
            if (edgeRow || x < band || x >= image.cols - band) {
                const cv::Vec3d basis(1, x, y);
                normal += basis * basis.t();
                rhs += basis * static_cast<double>(row[x]);
            }
        }
    }
    cv::Vec3d solution;
    if (!cv::solve(normal, rhs, solution, cv::DECOMP_SVD)) {
        return {};
    }
    return {solution[0], solution[1], solution[2]};
}

float percentile(const cv::Mat& image, double fraction) {
    std::vector<float> values(image.begin<float>(), image.end<float>());
    const auto k = static_cast<std::size_t>(fraction * static_cast<double>(values.size() - 1));
    std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
    return values[k];
}

// Minimum contrast between background and ink for a picture to hold a stroke at all.
constexpr float kMinimumContrast = 0.1f;
// Stretched values below this are paper texture or sensor noise, not ink.
constexpr float kNoiseFloor = 0.08f;
// Connected ink regions smaller than this fraction of the largest one are specks.
constexpr double kSpeckFraction = 0.02;

}  // namespace

GrayImage inkFromPicture(const GrayImage& grey) {
    if (grey.empty()) {
        throw InputError("image is empty (0×0 pixels)");
    }
    cv::Mat image = asMat(grey).clone();
    BackgroundPlane background = fitBorderPlane(image);
    if (background.at(image.cols / 2, image.rows / 2) > 0.5f) {
        // Dark ink on light paper: invert to the paper's convention (§3.4, last step).
        image = 1.0f - image;
        background = {1.0 - background.a, -background.b, -background.c};
    }
    for (int y = 0; y < image.rows; ++y) {
        float* row = image.ptr<float>(y);
        for (int x = 0; x < image.cols; ++x) {
            row[x] -= background.at(x, y);
        }
    }
    const float peak = percentile(image, 0.999);
    if (peak < kMinimumContrast) {
        throw InputError("image has no ink: it is uniform (contrast " + std::to_string(peak) + ")");
    }
    image /= peak;
    cv::threshold(image, image, 1.0, 1.0, cv::THRESH_TRUNC);
    cv::threshold(image, image, kNoiseFloor, 0.0, cv::THRESH_TOZERO);

    cv::Mat mask, labels, stats, centroids;
    cv::compare(image, 0.25, mask, cv::CMP_GT);
    const int count = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
    int largest = 0;
    for (int label = 1; label < count; ++label) {
        largest = std::max(largest, stats.at<int>(label, cv::CC_STAT_AREA));
    }
    std::vector<std::uint8_t> isSpeck(static_cast<std::size_t>(count), 0);
    for (int label = 1; label < count; ++label) {
        isSpeck[static_cast<std::size_t>(label)] =
            stats.at<int>(label, cv::CC_STAT_AREA) < kSpeckFraction * largest ? 255 : 0;
    }
    cv::Mat specks(labels.size(), CV_8UC1);
    for (int y = 0; y < labels.rows; ++y) {
        const int* labelRow = labels.ptr<int>(y);
        std::uint8_t* speckRow = specks.ptr<std::uint8_t>(y);
        for (int x = 0; x < labels.cols; ++x) {
            speckRow[x] = isSpeck[static_cast<std::size_t>(labelRow[x])];
        }
    }
    // Clear the specks together with their faint anti-aliased halo.
    cv::dilate(specks, specks, cv::Mat(), cv::Point(-1, -1), 2);
    image.setTo(0.0f, specks);
    GrayImage ink(grey.width, grey.height);
    image.copyTo(asMat(ink));
    return ink;
}

}  // namespace calligraphy
