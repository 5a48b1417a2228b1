// SPDX-License-Identifier: Apache-2.0
// The evaluator's speed (issue: ≥ 1.5× PyTorch's scoring throughput at batch 60 and 480,
// ≥ 5× at batch 1, an epoch of 4,500 images no slower than PyTorch's). Items = images.
// tools/torch_reference_benchmark.py measures the same network in PyTorch, side by side.

#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "core/random.h"
#include "evaluation/evaluator_training.h"
#include "evaluation/stroke_evaluator.h"
#include "nn/bf16_gemm.h"
#include "nn/gemm.h"
#include "nn/precision.h"
#include "strokes/dataset_file.h"
#include "strokes/training_sets.h"

using namespace calligraphy;

namespace {

// Real stroke images, repeated to the requested count.
std::vector<GrayImage> strokeImages(std::size_t count) {
    static const std::vector<GrayImage> real = [] {
        const StrokeDataset& dataset = defaultDataset();
        return renderSamples(dataset, selectClassSamples(dataset, StrokeClass::Na).train);
    }();
    std::vector<GrayImage> images;
    for (std::size_t i = 0; i < count; ++i) {
        images.push_back(real[i % real.size()]);
    }
    return images;
}

}  // namespace

static void BM_ScoreBatch(benchmark::State& state) {
    StrokeEvaluator evaluator(StrokeClass::Na);
    evaluator.autoEncoder().initialize(1);
    const std::vector<GrayImage> images = strokeImages(static_cast<std::size_t>(state.range(0)));
    evaluator.score(images);  // warm-up: the learner scores with the same evaluator again and again
    for (auto _ : state) {
        benchmark::DoNotOptimize(evaluator.score(images));
    }
    state.SetItemsProcessed(state.iterations() * state.range(0));
    state.SetLabel(std::string(nn::gemmBackend()) + ", scoring in " +
                   std::string(nn::precisionName(nn::scoringPrecision())));
}
BENCHMARK(BM_ScoreBatch)->Arg(1)->Arg(60)->Arg(480)->UseRealTime()->Unit(benchmark::kMillisecond);

// One epoch of 4,500 images (the paper's 9 × 500) in batches of 64 with Adam.
static void BM_TrainEpoch(benchmark::State& state) {
    StrokeEvaluator evaluator(StrokeClass::Na);
    const std::vector<GrayImage> images = strokeImages(5000);  // 4,500 train + 500 validation
    TrainingOptions options;
    options.maxEpochs = 1;
    options.validationFraction = 0.1;
    for (auto _ : state) {
        trainEvaluator(evaluator, images, options);
    }
    state.SetItemsProcessed(state.iterations() * 4500);
}
BENCHMARK(BM_TrainEpoch)->UseRealTime()->Unit(benchmark::kSecond)->Iterations(1);

namespace {

// n × n matrices of uniform values for the peak benchmarks: a, b and the product c.
struct SquareProduct {
    explicit SquareProduct(int size)
        : n(size), a(static_cast<std::size_t>(n) * n), b(a.size()), c(a.size()) {
        Random random(3);
        for (float& v : a)
            v = static_cast<float>(random.uniform());
        for (float& v : b)
            v = static_cast<float>(random.uniform());
    }
    // 2·n³ flops per product: the FLOPS counter is the rate reached.
    void countFlops(benchmark::State& state) const {
        state.counters["FLOPS"] = benchmark::Counter(
            2.0 * n * n * static_cast<double>(n) * static_cast<double>(state.iterations()),
            benchmark::Counter::kIsRate);
    }
    int n;
    std::vector<float> a, b, c;
};

}  // namespace

// The machine's single-precision matrix-multiply peak through the same gemm() the network
// uses.
static void BM_GemmPeak(benchmark::State& state) {
    SquareProduct p(static_cast<int>(state.range(0)));
    for (auto _ : state) {
        nn::gemm(false, false, p.n, p.n, p.n, 1.0f, p.a.data(), p.n, p.b.data(), p.n, 0.0f,
                 p.c.data(), p.n);
        benchmark::ClobberMemory();
    }
    p.countFlops(state);
    state.SetLabel(nn::gemmBackend());
}
BENCHMARK(BM_GemmPeak)->Arg(1024)->Arg(2048)->UseRealTime()->Unit(benchmark::kMillisecond);

// The same products in bf16 (nn/bf16_gemm.h: operands rounded to bf16, fp32 accumulation),
// counting the per-product packing of B as scoring pays it; A is packed once, as weights are.
static void BM_GemmPeakBf16(benchmark::State& state) {
    if (!nn::bf16::cpuSupported()) {
        state.SkipWithError("this CPU has no AVX512_BF16");
        return;
    }
    SquareProduct p(static_cast<int>(state.range(0)));
    nn::bf16::WordBuffer packedA, packedB;
    const int pairs = nn::bf16::packRows(p.a.data(), p.n, false, p.n, p.n, packedA);
    for (auto _ : state) {
        nn::bf16::packPanels(p.b.data(), p.n, false, p.n, p.n, packedB);
        nn::bf16::multiply(p.n, p.n, pairs, packedA.data(), packedB.data(), 0.0f, p.c.data(), p.n);
        benchmark::ClobberMemory();
    }
    p.countFlops(state);
}
BENCHMARK(BM_GemmPeakBf16)->Arg(1024)->Arg(2048)->UseRealTime()->Unit(benchmark::kMillisecond);
