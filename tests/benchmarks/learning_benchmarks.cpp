// SPDX-License-Identifier: Apache-2.0
// The learner's speed. BM_Generation is one generation of Algorithm 1 at the paper's settings
// (Np = 60, T = 6, l = 8, kinematic writer): 2·Np·l = 960 strokes sampled, written and scored.
// The target: 9 classes × 2000 generations ≤ 45 min, i.e. ≤ 150 ms per generation.
// BM_GenerationClassFitness is the same generation with the default (class) fitness.
// Counters: the generation's split into writing, scoring and DE (ms per generation).

#include <benchmark/benchmark.h>

#include "learning/differential_evolution.h"
#include "learning/stroke_learner.h"
#include "learning/stroke_priors.h"
#include "learning/stroke_type_training.h"
#include "learning/test_problems.h"
#include "strokes/dataset_file.h"

using namespace calligraphy;

// One generation of `learner` per iteration, with its split into writing, scoring and DE.
static void runGenerations(benchmark::State& state, StrokeLearner& learner) {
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

static LearnSettings paperGenerationSettings(FitnessKind fitness) {
    LearnSettings settings;
    settings.fitness = fitness;
    settings.stroke = StrokeClass::Na;
    settings.generations = 1000000;
    return settings;
}

static void BM_Generation(benchmark::State& state) {
    StrokeEvaluator evaluator(StrokeClass::Na);
    evaluator.autoEncoder().initialize(1);  // the cost does not depend on the weights
    const auto writer = makeStrokeWriter(WriterKind::Kinematic);
    // Eq. 14 alone, the paper's free points.
    StrokeLearner learner(paperGenerationSettings(FitnessKind::Paper), *writer, evaluator);
    runGenerations(state, learner);
}
BENCHMARK(BM_Generation)->UseRealTime()->Unit(benchmark::kMillisecond)->MinTime(3.0);

// The default fitness at the paper's settings: the pen-path model, the classifier's reading and
// the real strokes' priors on top of Eq. 10 (what the paper preset's 71 min of learning run).
static void BM_GenerationClassFitness(benchmark::State& state) {
    StrokeEvaluator evaluator(StrokeClass::Na);
    evaluator.autoEncoder().initialize(1);
    StrokeTypeClassifier classifier(strokeTypeLabels(defaultDataset()));
    classifier.initialize(1);
    const StrokePriors priors = measureStrokePriors(defaultDataset(), StrokeClass::Na);
    const auto writer = makeStrokeWriter(WriterKind::Kinematic);
    StrokeLearner learner(paperGenerationSettings(FitnessKind::Class), *writer, evaluator);
    learner.setGuide(FitnessGuide{&classifier, &priors});
    runGenerations(state, learner);
}
BENCHMARK(BM_GenerationClassFitness)->UseRealTime()->Unit(benchmark::kMillisecond)->MinTime(3.0);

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
