// SPDX-License-Identifier: Apache-2.0
#include "export/gallery_samples.h"

#include "core/random.h"
#include "core/seed_salts.h"

namespace calligraphy {

std::vector<StrokeTrajectory> modelSamples(const TrajectoryModel& model, PointOrder order,
                                           int count, std::uint64_t seed) {
    std::vector<StrokeTrajectory> samples;
    const std::uint64_t base = mix64(seed);
    for (int s = 0; s < count; ++s) {
        Random random(base ^ mix64(static_cast<std::uint64_t>(s)));
        samples.push_back(sampleTrajectory(model, order, random));
    }
    return samples;
}

std::vector<StrokeTrajectory> galleryTrajectories(const LearnedModel& learned, int count,
                                                  std::uint64_t runSeed) {
    return modelSamples(learned.model, learned.order, count, seed_salts::gallerySeed(runSeed));
}

}  // namespace calligraphy
