// The learner's speed. BM_Generation is one generation of Algorithm 1 at the paper's settings
// (Np = 60, T = 6, l = 8, kinematic writer): 2·Np·l = 960 strokes sampled, written and scored.
// The target: 9 classes × 2000 generations ≤ 45 min, i.e. ≤ 150 ms per generation.
// Counters: the generation's split into writing, scoring and DE (ms per generation).

#include <benchmark/benchmark.h>

#include "learning/differential_evolution.h"
#include "learning/stroke_learner.h"
#include "learning/test_problems.h"

using namespace calligraphy;

static void BM_Generation(benchmark::State& state) {
    StrokeEvaluator evaluator(StrokeClass::Na);
    evaluator.autoEncoder().initialize(1);  // the cost does not depend on the weights
    const auto writer = makeStrokeWriter(WriterKind::Kinematic);
    LearnSettings settings;
    settings.fitness = FitnessKind::Paper;  // Eq. 14 alone: the class fitness adds the classifier
    settings.stroke = StrokeClass::Na;
    settings.generations = 1000000;
    StrokeLearner learner(settings, *writer, evaluator);
    learner.start();
    learner.step();  // warm-up
    const double writing0 = learner.writingSeconds(), scoring0 = learner.scoringSeconds(),
                 de0 = learner.deSeconds();
    for (auto _ : state) {
        benchmark::DoNotOptimize(learner.step());
    }
    const double n = static_cast<double>(state.iterations());
    state.counters["writing_ms"] = 1000.0 * (learner.writingSeconds() - writing0) / n;
    state.counters["scoring_ms"] = 1000.0 * (learner.scoringSeconds() - scoring0) / n;
    state.counters["de_ms"] = 1000.0 * (learner.deSeconds() - de0) / n;
    state.SetItemsProcessed(state.iterations() * 960);  // strokes
}
BENCHMARK(BM_Generation)->UseRealTime()->Unit(benchmark::kMillisecond)->MinTime(3.0);

// DE's own overhead: one generation on a cheap problem of the trajectory model's size.
static void BM_DeGenerationOnly(benchmark::State& state) {
    TestProblem sphere(TestFunction::Sphere, 36);
    DeSettings settings;
    settings.reevaluateTargets = true;
    DePopulation population = initialiseDe(sphere, settings);
    for (auto _ : state) {
        benchmark::DoNotOptimize(evolveDeGeneration(sphere, settings, population));
    }
}
BENCHMARK(BM_DeGenerationOnly)->Unit(benchmark::kMicrosecond);
