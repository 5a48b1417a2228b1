// SPDX-License-Identifier: Apache-2.0
#include "evaluation/stroke_evaluator.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/errors.h"
#include "core/parallel.h"
#include "evaluation/stroke_score.h"

namespace calligraphy {

namespace {
// Images per forward pass: large enough for efficient products, small enough for the cache.
constexpr std::size_t kScoreBatch = 480;
constexpr int kSide = AutoEncoder::kImageSize;
constexpr std::size_t kPixels = static_cast<std::size_t>(kSide) * kSide;
}  // namespace

nn::Tensor imagesToBatch(const std::vector<GrayImage>& images, std::size_t first,
                         std::size_t count) {
    nn::Tensor batch;
    imagesToBatch(images, first, count, batch);
    return batch;
}

void imagesToBatch(const std::vector<GrayImage>& images, std::size_t first, std::size_t count,
                   nn::Tensor& batch) {
    batch.resize({static_cast<int>(count), 1, kSide, kSide});
    for (std::size_t i = 0; i < count; ++i) {
        const GrayImage& image = images[first + i];
        if (image.width != kSide || image.height != kSide) {
            throw InputError("image " + std::to_string(first + i) + " is " +
                             std::to_string(image.width) + "×" + std::to_string(image.height) +
                             ", the evaluator needs 28×28 (normalise it first)");
        }
        if (!std::all_of(image.pixels.begin(), image.pixels.end(),
                         [](float v) { return std::isfinite(v); })) {
            throw InputError("image " + std::to_string(first + i) + " has a NaN or infinite pixel");
        }
        std::memcpy(batch.item(static_cast<int>(i)), image.pixels.data(), sizeof(float) * kPixels);
    }
}

std::vector<double> StrokeEvaluator::score(const std::vector<GrayImage>& images) {
    return score(images, nn::scoringPrecision());
}

std::vector<double> StrokeEvaluator::score(const std::vector<GrayImage>& images,
                                           nn::Precision precision) {
    std::vector<double> scores;
    scores.reserve(images.size());
    for (std::size_t first = 0; first < images.size(); first += kScoreBatch) {
        const std::size_t count = std::min(kScoreBatch, images.size() - first);
        // Into the evaluator's own buffer: a fresh 1.5 MB batch per call is fresh pages, and
        // faulting them in cost the learner about 5 % of a generation.
        nn::Tensor& batch = batch_;
        imagesToBatch(images, first, count, batch);
        const nn::Tensor& reconstruction = autoEncoder_.reconstruct(batch, precision);
        // On both cores (a generation's 480 scores on one were ~1 % of it, the other idle).
        const std::size_t offset = scores.size();
        scores.resize(offset + count);
        parallelFor(
            count,
            [&](std::size_t i) {
                scores[offset + i] = strokeScore(batch.item(static_cast<int>(i)),
                                                 reconstruction.item(static_cast<int>(i)), kPixels);
            },
            kPixels);
    }
    return scores;
}

std::vector<GrayImage> StrokeEvaluator::reconstruct(const std::vector<GrayImage>& images) {
    std::vector<GrayImage> reconstructions;
    for (std::size_t first = 0; first < images.size(); first += kScoreBatch) {
        const std::size_t count = std::min(kScoreBatch, images.size() - first);
        const nn::Tensor& output =
            autoEncoder_.reconstruct(imagesToBatch(images, first, count), nn::scoringPrecision());
        for (std::size_t i = 0; i < count; ++i) {
            GrayImage image(kSide, kSide);
            std::memcpy(image.pixels.data(), output.item(static_cast<int>(i)),
                        sizeof(float) * kPixels);
            reconstructions.push_back(std::move(image));
        }
    }
    return reconstructions;
}

}  // namespace calligraphy
