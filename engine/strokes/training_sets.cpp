// SPDX-License-Identifier: Apache-2.0
#include "strokes/training_sets.h"

#include "core/errors.h"

#include <algorithm>

#include "core/parallel.h"
#include "strokes/stroke_rendering.h"

namespace calligraphy {

std::size_t ClassSelection::realTrainCount() const {
    return static_cast<std::size_t>(std::count_if(
        train.begin(), train.end(), [](const SampleSpec& s) { return !s.augmentation; }));
}

std::size_t ClassSelection::augmentedTrainCount() const {
    return train.size() - realTrainCount();
}

namespace {

// `count` distinct elements of `pool` (partial Fisher–Yates), returned in pool order.
std::vector<StrokeRef> drawWithoutReplacement(std::vector<StrokeRef> pool, std::size_t count,
                                              Random& random) {
    count = std::min(count, pool.size());
    for (std::size_t i = 0; i < count; ++i) {
        std::swap(pool[i], pool[i + random.below(pool.size() - i)]);
    }
    pool.resize(count);
    std::sort(pool.begin(), pool.end(), [](const StrokeRef& a, const StrokeRef& b) {
        return a.character != b.character ? a.character < b.character : a.stroke < b.stroke;
    });
    return pool;
}

}  // namespace

bool isLearnable(const StrokeDataset& dataset, StrokeClass stroke) {
    return dataset.strokesOf(stroke, Split::Train).size() >= kMinimumLearningStrokes;
}

void requireLearnable(const StrokeDataset& dataset, StrokeClass stroke) {
    if (isLearnable(dataset, stroke)) {
        return;
    }
    const StrokeClassInfo& info = strokeClassInfo(stroke);
    const std::size_t count = dataset.strokesOf(stroke, Split::Train).size();
    throw InputError("stroke type " + std::string(info.id) + " (" + std::string(info.hanzi) +
                     ") has " + std::to_string(count) + " real training stroke" +
                     (count == 1 ? "" : "s") + ", too few to learn from (at least " +
                     std::to_string(kMinimumLearningStrokes) + "): characters write it with " +
                     std::string(strokeClassInfo(info.writtenBy).id) + "'s model");
}

std::vector<StrokeClass> learnableStrokeTypes(const StrokeDataset& dataset) {
    std::vector<StrokeClass> types;
    for (const StrokeClassInfo& info : strokeTypeTable()) {
        if (isLearnable(dataset, info.stroke)) {
            types.push_back(info.stroke);
        }
    }
    return types;
}

ClassSelection selectClassSamples(const StrokeDataset& dataset, StrokeClass stroke,
                                  const SelectionOptions& options) {
    requireLearnable(dataset, stroke);
    ClassSelection selection;
    selection.stroke = stroke;
    const std::vector<StrokeRef>& trainPool = dataset.strokesOf(stroke, Split::Train);
    const std::vector<StrokeRef>& testPool = dataset.strokesOf(stroke, Split::Test);
    selection.availableTrain = trainPool.size();
    selection.availableTest = testPool.size();

    // One stream per class, so a class's sets do not change when another class's do.
    Random random(mix64(options.seed ^ (static_cast<std::uint64_t>(stroke) + 1)));
    for (const StrokeRef& ref : drawWithoutReplacement(trainPool, options.trainSize, random)) {
        selection.train.push_back({ref, std::nullopt});
    }
    while (!trainPool.empty() && selection.train.size() < options.trainSize) {
        const StrokeRef& source = trainPool[random.below(trainPool.size())];
        selection.train.push_back({source, drawAugmentation(random)});
    }
    for (const StrokeRef& ref : drawWithoutReplacement(testPool, options.testSize, random)) {
        selection.test.push_back({ref, std::nullopt});
    }
    return selection;
}

GrayImage renderSample(const StrokeDataset& dataset, const SampleSpec& sample,
                       const NormalizationSpec& spec) {
    return renderStrokeImage(dataset.stroke(sample.source).outline,
                             sample.augmentation.value_or(Augmentation{}), spec);
}

std::vector<GrayImage> renderSamples(const StrokeDataset& dataset,
                                     const std::vector<SampleSpec>& samples,
                                     const NormalizationSpec& spec) {
    std::vector<GrayImage> images(samples.size());
    parallelFor(samples.size(),
                [&](std::size_t i) { images[i] = renderSample(dataset, samples[i], spec); });
    return images;
}

}  // namespace calligraphy
