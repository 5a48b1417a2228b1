// SPDX-License-Identifier: Apache-2.0
#include "pipeline/style_variants.h"

#include <algorithm>
#include <limits>

#include "core/errors.h"

namespace calligraphy {

namespace {

double squaredDistance(const GrayImage& a, const GrayImage& b) {
    double sum = 0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) {
        const double d = static_cast<double>(a.pixels[i]) - b.pixels[i];
        sum += d * d;
    }
    return sum;
}

GrayImage meanImage(const std::vector<GrayImage>& images, const std::vector<std::size_t>& which) {
    GrayImage mean(images.front().width, images.front().height, 0.0f);
    for (const std::size_t i : which) {
        for (std::size_t p = 0; p < mean.pixels.size(); ++p) {
            mean.pixels[p] += images[i].pixels[p];
        }
    }
    for (float& value : mean.pixels) {
        value /= static_cast<float>(std::max<std::size_t>(1, which.size()));
    }
    return mean;
}

std::size_t farthest(const std::vector<GrayImage>& images, const std::vector<GrayImage>& from) {
    std::size_t best = 0;
    double bestDistance = -1;
    for (std::size_t i = 0; i < images.size(); ++i) {
        double nearest = std::numeric_limits<double>::infinity();
        for (const GrayImage& centre : from) {
            nearest = std::min(nearest, squaredDistance(images[i], centre));
        }
        if (nearest > bestDistance) {  // strict: ties go to the lowest index
            bestDistance = nearest;
            best = i;
        }
    }
    return best;
}

}  // namespace

std::vector<StyleVariant> findStyleVariants(const std::vector<GrayImage>& images, int k) {
    if (k < 1 || images.size() < static_cast<std::size_t>(k)) {
        throw InputError("style variants: need at least k = " + std::to_string(k) +
                         " images, got " + std::to_string(images.size()));
    }
    for (const GrayImage& image : images) {
        if (image.width != images.front().width || image.height != images.front().height) {
            throw InputError("style variants: the images differ in size");
        }
    }
    std::vector<std::size_t> all(images.size());
    for (std::size_t i = 0; i < all.size(); ++i) {
        all[i] = i;
    }
    std::vector<GrayImage> centres;
    centres.push_back(images[farthest(images, {meanImage(images, all)})]);
    while (centres.size() < static_cast<std::size_t>(k)) {
        centres.push_back(images[farthest(images, centres)]);
    }
    std::vector<std::size_t> assignment(images.size(), 0);
    for (int iteration = 0; iteration < 100; ++iteration) {
        bool changed = iteration == 0;
        for (std::size_t i = 0; i < images.size(); ++i) {
            std::size_t nearest = 0;
            for (std::size_t c = 1; c < centres.size(); ++c) {
                if (squaredDistance(images[i], centres[c]) <
                    squaredDistance(images[i], centres[nearest])) {
                    nearest = c;
                }
            }
            changed = changed || nearest != assignment[i];
            assignment[i] = nearest;
        }
        if (!changed) {
            break;
        }
        for (std::size_t c = 0; c < centres.size(); ++c) {
            std::vector<std::size_t> members;
            for (std::size_t i = 0; i < images.size(); ++i) {
                if (assignment[i] == c) {
                    members.push_back(i);
                }
            }
            if (!members.empty()) {
                centres[c] = meanImage(images, members);
            }
        }
    }
    std::vector<StyleVariant> styles;
    for (std::size_t c = 0; c < centres.size(); ++c) {
        StyleVariant style;
        for (std::size_t i = 0; i < images.size(); ++i) {
            if (assignment[i] == c) {
                style.members.push_back(i);
            }
        }
        if (style.members.empty()) {
            continue;
        }
        style.centre = meanImage(images, style.members);
        std::stable_sort(style.members.begin(), style.members.end(),
                         [&](std::size_t a, std::size_t b) {
                             return squaredDistance(images[a], style.centre) <
                                    squaredDistance(images[b], style.centre);
                         });
        styles.push_back(std::move(style));
    }
    std::stable_sort(styles.begin(), styles.end(),
                     [](const StyleVariant& a, const StyleVariant& b) {
                         return a.members.size() > b.members.size();
                     });
    return styles;
}

}  // namespace calligraphy
