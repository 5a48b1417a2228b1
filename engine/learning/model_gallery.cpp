// SPDX-License-Identifier: Apache-2.0
#include "learning/model_gallery.h"

#include "core/seed_salts.h"

namespace calligraphy {

std::vector<GrayImage> writeModelGallery(StrokeFitness& fitness, const std::vector<double>& omega,
                                         int count, std::uint64_t runSeed,
                                         std::vector<double>* scores,
                                         std::vector<SampleMeasure>* measures) {
    return fitness.writeSamples(omega, count, seed_salts::gallerySeed(runSeed), scores, measures);
}

std::uint64_t styleGallerySeed(std::uint64_t runSeed, std::size_t variant) {
    return runSeed ^ mix64(seed_salts::kStyles + variant);
}

}  // namespace calligraphy
