// SPDX-License-Identifier: Apache-2.0
// Dataset costs the studio pays at start-up and while training: decoding the embedded file,
// rendering a stroke to the scored 28×28 image, importing a user's picture.

#include <benchmark/benchmark.h>

#include <vector>

#include "strokes/dataset_file.h"
#include "strokes/embedded_dataset.h"
#include "strokes/image_import.h"
#include "strokes/stroke_rendering.h"
#include "strokes/training_sets.h"

using namespace calligraphy;

static void BM_DecodeEmbeddedDataset(benchmark::State& state) {
    const std::vector<std::uint8_t> bytes(embeddedDatasetBegin(), embeddedDatasetEnd());
    for (auto _ : state) {
        benchmark::DoNotOptimize(decodeDataset(bytes, "embedded"));
    }
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * bytes.size()));
}
BENCHMARK(BM_DecodeEmbeddedDataset)->Unit(benchmark::kMillisecond);

// Items = images: one class's 500 training images, rendered on all cores.
static void BM_RenderTrainingSet(benchmark::State& state) {
    const StrokeDataset& dataset = defaultDataset();
    const ClassSelection selection =
        selectClassSamples(dataset, static_cast<StrokeClass>(state.range(0)));
    for (auto _ : state) {
        benchmark::DoNotOptimize(renderSamples(dataset, selection.train));
    }
    state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * selection.train.size()));
}
BENCHMARK(BM_RenderTrainingSet)
    ->Arg(static_cast<int>(StrokeClass::Heng))
    ->Arg(static_cast<int>(StrokeClass::HengXieGou))  // mostly augmented
    ->Unit(benchmark::kMillisecond);

static void BM_ImportPhoto(benchmark::State& state) {
    const StrokeDataset& dataset = defaultDataset();
    const OutlinePath& outline =
        dataset.stroke(dataset.strokesOf(StrokeClass::Na, Split::Test)[0]).outline;
    GrayImage photo = rasterizeOutlines(flattenOutline(outline), static_cast<int>(state.range(0)));
    for (float& value : photo.pixels) {
        value = 0.9f - 0.8f * value;  // dark ink on light paper
    }
    for (auto _ : state) {
        benchmark::DoNotOptimize(importStrokePicture(photo));
    }
}
BENCHMARK(BM_ImportPhoto)->Arg(500)->Arg(2000)->Unit(benchmark::kMillisecond);
