// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <vector>

#include "core/gray_image.h"
#include "learning/stroke_fitness.h"

namespace calligraphy {

/// The gallery of a learnt model ω: `count` samples drawn with the run's gallery seed
/// (seed_salts::gallerySeed(runSeed)), written by the fitness's writer and scored by its
/// evaluator, exactly as a generation's samples are written (StrokeFitness::writeSamples). The
/// one way a gallery is made: StrokeLearner::gallery (so `--batch learn` and `run`) and the
/// studio's gallery panel both call it, so the same model and seed give the same images with
/// either writer. Sample i is galleryTrajectories(…)[i] of export/gallery_samples.h.
std::vector<GrayImage> writeModelGallery(StrokeFitness& fitness, const std::vector<double>& omega,
                                         int count, std::uint64_t runSeed,
                                         std::vector<double>* scores = nullptr,
                                         std::vector<SampleMeasure>* measures = nullptr);

/// The run seed a style variant's gallery is drawn with (number `variant` of
/// LearnState::styleVariants): another stream than the model's gallery, the same for the same
/// run.
std::uint64_t styleGallerySeed(std::uint64_t runSeed, std::size_t variant);

}  // namespace calligraphy
