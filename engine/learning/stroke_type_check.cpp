// SPDX-License-Identifier: Apache-2.0
#include "learning/stroke_type_check.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/parallel.h"
#include "core/statistics.h"
#include "strokes/training_sets.h"

namespace calligraphy {

namespace {

std::vector<float> boxBlur(const std::vector<float>& in, int w, int h) {
    std::vector<float> out(in.size(), 0.0f);
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            float sum = 0;
            for (int dy = -1; dy <= 1; ++dy) {
                for (int dx = -1; dx <= 1; ++dx) {
                    const int xx = x + dx, yy = y + dy;
                    if (xx >= 0 && yy >= 0 && xx < w && yy < h) {
                        sum += in[static_cast<std::size_t>(yy * w + xx)];
                    }
                }
            }
            out[static_cast<std::size_t>(y * w + x)] = sum / 9.0f;
        }
    }
    return out;
}

std::vector<float> features(const GrayImage& image) {
    std::vector<float> f =
        boxBlur(boxBlur(image.pixels, image.width, image.height), image.width, image.height);
    double norm = 0;
    for (const float v : f) {
        norm += static_cast<double>(v) * v;
    }
    const float scale = norm > 0 ? static_cast<float>(1.0 / std::sqrt(norm)) : 0.0f;
    for (float& v : f) {
        v *= scale;
    }
    return f;
}

double cosineDistance(const std::vector<float>& a, const std::vector<float>& b) {
    double dot = 0;
    for (std::size_t p = 0; p < a.size(); ++p) {
        dot += static_cast<double>(a[p]) * b[p];
    }
    return 1.0 - dot;
}

}  // namespace

StrokeTypeCheck::StrokeTypeCheck(const StrokeDataset& dataset, std::size_t perClass, int k,
                                 double rejectQuantile)
    : k_(std::max(1, k)) {
    for (const StrokeClassInfo& info : strokeClassTable()) {
        std::vector<SampleSpec> test = selectClassSamples(dataset, info.stroke).test;
        if (test.size() > perClass) {
            test.resize(perClass);
        }
        for (const GrayImage& image : renderSamples(dataset, test)) {
            references_.push_back(features(image));
            labels_.push_back(info.stroke);
        }
    }
    // Leave-one-out nearest distance of each reference within its class → per-class threshold.
    std::vector<double> nearest(references_.size(), 2.0);
    parallelFor(
        references_.size(),
        [&](std::size_t a) {
            for (std::size_t b = 0; b < references_.size(); ++b) {
                if (b != a && labels_[b] == labels_[a]) {
                    nearest[a] =
                        std::min(nearest[a], cosineDistance(references_[a], references_[b]));
                }
            }
        },
        perClass * 784);
    for (const StrokeClassInfo& info : strokeClassTable()) {
        std::vector<double> own;
        for (std::size_t r = 0; r < references_.size(); ++r) {
            if (labels_[r] == info.stroke) {
                own.push_back(nearest[r]);
            }
        }
        threshold_[static_cast<std::size_t>(info.stroke)] =
            own.empty() ? 2.0 : quantile(own, rejectQuantile);
    }
}

std::vector<std::optional<StrokeClass>> StrokeTypeCheck::classify(
    const std::vector<GrayImage>& images) const {
    std::vector<std::optional<StrokeClass>> result(images.size());
    parallelFor(
        images.size(),
        [&](std::size_t i) {
            const std::vector<float> query = features(images[i]);
            std::vector<std::pair<double, std::size_t>> distances(references_.size());
            for (std::size_t r = 0; r < references_.size(); ++r) {
                distances[r] = {cosineDistance(query, references_[r]), r};
            }
            const std::size_t k =
                std::min<std::size_t>(static_cast<std::size_t>(k_), distances.size());
            std::partial_sort(distances.begin(), distances.begin() + static_cast<std::ptrdiff_t>(k),
                              distances.end());
            std::array<int, kStrokeClassCount> votes{};
            for (std::size_t n = 0; n < k; ++n) {
                ++votes[static_cast<std::size_t>(labels_[distances[n].second])];
            }
            // Majority; a tie goes to the class of the nearest neighbour among the tied.
            const int most = *std::max_element(votes.begin(), votes.end());
            for (std::size_t n = 0; n < k; ++n) {
                const StrokeClass c = labels_[distances[n].second];
                if (votes[static_cast<std::size_t>(c)] == most) {
                    // distances[n] is the nearest of class c: as close as real strokes are?
                    if (distances[n].first <= threshold_[static_cast<std::size_t>(c)]) {
                        result[i] = c;
                    }
                    break;
                }
            }
        },
        references_.size() * 784);
    return result;
}

double StrokeTypeCheck::recognitionRate(const std::vector<GrayImage>& images,
                                        StrokeClass expected) const {
    if (images.empty()) {
        return 0.0;
    }
    const std::vector<std::optional<StrokeClass>> found = classify(images);
    return static_cast<double>(
               std::count(found.begin(), found.end(), std::optional<StrokeClass>(expected))) /
           static_cast<double>(found.size());
}

double meanPairwiseDifference(const std::vector<GrayImage>& images) {
    double sum = 0;
    std::size_t pairs = 0;
    for (std::size_t a = 0; a < images.size(); ++a) {
        for (std::size_t b = a + 1; b < images.size(); ++b) {
            double difference = 0;
            for (std::size_t p = 0; p < images[a].pixels.size(); ++p) {
                difference += std::abs(images[a].pixels[p] - images[b].pixels[p]);
            }
            sum += difference / static_cast<double>(images[a].pixels.size());
            ++pairs;
        }
    }
    return pairs ? sum / static_cast<double>(pairs) : 0.0;
}

}  // namespace calligraphy
