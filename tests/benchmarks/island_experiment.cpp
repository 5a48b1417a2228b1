// SPDX-License-Identifier: Apache-2.0
// The island model for one stroke (docs/learner.md, "Islands"): does learning.islands — I DE
// populations of Np learning side by side, the best of each migrating along a ring every K
// generations and replacing the next island's worst member when better (pagmo2's archipelago, ring
// topology, "fair" replacement; DeSettings::islands) — reach a better model per wall-clock minute
// than one population?
//
//   calligraphy-island-experiment CACHE CLASS SEED one|islands|separate [ISLANDS] [G] [K]
//
// CACHE is a main job's evaluator cache key folder (ROOT/<key>: the class's evaluator and the
// stroke-type classifier), CLASS a class or type id. Settings are the quick preset's (Np = 24,
// l = 8, T = 6, the class fitness). "one" learns with one population for ISLANDS × G
// generations, "islands" with ISLANDS islands for G generations and migration every K,
// "separate" the same islands without migration (the control): the same number of strokes
// written and scored, so the same wall clock (a generation's batch of all islands splits over
// the threads as one population's does). Prints one JSON line: the final ω_Δ's fitness (its
// final selection's re-score from 25 fresh samples), and a 100-sample gallery of it: the mean
// class quality and the share the classifier reads as the class.

#include <algorithm>
#include <chrono>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/parallel.h"
#include "evaluation/model_file.h"
#include "evaluation/stroke_type_classifier.h"
#include "learning/stroke_learner.h"
#include "learning/stroke_priors.h"
#include "robot/writing_setup.h"
#include "strokes/dataset_file.h"

using namespace calligraphy;
namespace fs = std::filesystem;

namespace {

LearnSettings quickSettings(StrokeClass stroke, std::uint64_t seed, int generations) {
    LearnSettings settings;
    settings.stroke = stroke;
    settings.generations = generations;
    settings.populationSize = 24;
    settings.samples = 8;
    settings.seed = seed;
    return settings;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 5) {
        std::cerr << "usage: calligraphy-island-experiment CACHE CLASS SEED "
                     "one|islands|separate [ISLANDS=2] [G=200] [K=10]\n";
        return 2;
    }
    const fs::path cache = argv[1];
    const StrokeClass stroke = *strokeClassFromId(argv[2]);
    const std::uint64_t seed = std::stoull(argv[3]);
    const std::string mode = argv[4];
    const int count = argc > 5 ? std::stoi(argv[5]) : 2;
    const int generations = argc > 6 ? std::stoi(argv[6]) : 200;
    const int every = argc > 7 ? std::stoi(argv[7]) : 10;
    if (mode != "one" && mode != "islands" && mode != "separate") {
        std::cerr << "mode must be one, islands or separate (got " << mode << ")\n";
        return 2;
    }

    const StrokeDataset& dataset = defaultDataset();
    StrokeTypeClassifier classifier = loadStrokeTypeClassifier(strokeTypeClassifierPath(cache));
    const StrokePriors priors =
        measureStrokePriors(dataset, stroke, defaultWritingSetup().mapping.gamma);
    StrokeEvaluator evaluator = loadEvaluator(evaluatorPath(cache, stroke));
    const auto writer = makeStrokeWriter(WriterKind::Kinematic);
    LearnSettings settings = quickSettings(stroke, seed, generations);
    if (mode == "one") {
        settings.generations = count * generations;
    } else {
        settings.islands = count;
        // Without migration: the interval lies beyond the run.
        settings.migrationInterval = mode == "islands" ? every : generations + 1;
    }
    StrokeLearner learner(settings, *writer, evaluator);
    learner.setGuide({&classifier, &priors});
    learner.start();
    const auto begin = std::chrono::steady_clock::now();
    while (!learner.state().finished()) {
        learner.step();
    }
    std::vector<SampleMeasure> measures;
    learner.gallery(100, nullptr, &measures);
    double quality = 0, recognised = 0;
    for (const SampleMeasure& m : measures) {
        quality += m.quality / static_cast<double>(measures.size());
        recognised += (m.readAsClass ? 1.0 : 0.0) / static_cast<double>(measures.size());
    }
    nlohmann::ordered_json line = {
        {"class", argv[2]},
        {"seed", seed},
        {"mode", mode},
        {"islands", settings.islands},
        {"generations", settings.generations},
        {"migration_interval", mode == "islands" ? every : 0},
        {"fitness", learner.state().population.bestEverFitness},
        {"gallery_quality", quality},
        {"gallery_recognised", recognised},
        {"seconds",
         std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count()},
        {"threads", workerThreadCount()}};
    std::cout << line.dump() << "\n";
    return 0;
}
