// The island model for one stroke (issue 18), measured before it is built into calligraphy-mpi:
// does an archipelago — one DE population per core, the best of each migrating along a ring
// every k generations (pagmo2's archipelago with a ring topology and its "fair" replacement:
// a migrant replaces the worst member when it is better) — reach a better model per wall-clock
// minute than one population with the same cores?
//
//   calligraphy-island-experiment CACHE CLASS SEED one|islands [ISLANDS] [G] [K]
//
// CACHE is a main job's evaluator cache key folder (ROOT/<key>: the class's evaluator and the
// stroke-type classifier), CLASS a class or type id. Settings are the quick preset's (Np = 24,
// l = 8, T = 6, the class fitness). "one" runs one population for ISLANDS × G generations,
// "islands" ISLANDS populations of G generations each (seeds SEED, SEED + 1000, …) with migration
// every K: the same number of strokes written and scored, so on ISLANDS cores the same wall
// clock (one population splits its generations over the cores at 96 % efficiency on two, the
// islands run one a core). Each island steps on one thread here, in turn; what is measured is
// the model, not the time. Prints one JSON line: the final ω_Δ's fitness (re-scored from 25
// fresh samples by the final selection) and a 100-sample gallery of it: the mean class quality
// and the share the classifier reads as the class.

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

// Island i learns from seed SEED + i·stride: its first island shares the one population's seed,
// and the experiment's seeds 1, 2, 3, … never share another island.
constexpr std::uint64_t kIslandSeedStride = 1000;

struct Island {
    std::unique_ptr<StrokeEvaluator> evaluator;
    std::unique_ptr<StrokeWriter> writer;
    std::unique_ptr<StrokeLearner> learner;
};

LearnSettings quickSettings(StrokeClass stroke, std::uint64_t seed, int generations) {
    LearnSettings settings;
    settings.stroke = stroke;
    settings.generations = generations;
    settings.populationSize = 24;
    settings.samples = 8;
    settings.seed = seed;
    return settings;
}

std::size_t bestMember(const DePopulation& p) {
    return static_cast<std::size_t>(std::max_element(p.fitness.begin(), p.fitness.end()) -
                                    p.fitness.begin());
}

std::size_t worstMember(const DePopulation& p) {
    return static_cast<std::size_t>(std::min_element(p.fitness.begin(), p.fitness.end()) -
                                    p.fitness.begin());
}

// Every island's best goes to the next one along the ring and replaces its worst if better.
void migrateAlongRing(std::vector<Island>& islands) {
    std::vector<std::pair<std::vector<double>, double>> migrants;
    for (const Island& island : islands) {
        const DePopulation& p = island.learner->state().population;
        const std::size_t best = bestMember(p);
        migrants.emplace_back(p.members[best], p.fitness[best]);
    }
    for (std::size_t i = 0; i < islands.size(); ++i) {
        const auto& [member, fitness] = migrants[(i + islands.size() - 1) % islands.size()];
        LearnState state = islands[i].learner->state();
        const std::size_t worst = worstMember(state.population);
        if (fitness > state.population.fitness[worst]) {
            state.population.members[worst] = member;
            state.population.fitness[worst] = fitness;
            islands[i].learner->resume(std::move(state));
        }
    }
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 5) {
        std::cerr << "usage: calligraphy-island-experiment CACHE CLASS SEED one|islands "
                     "[ISLANDS=2] [G=200] [K=10]\n";
        return 2;
    }
    const fs::path cache = argv[1];
    const StrokeClass stroke = *strokeClassFromId(argv[2]);
    const std::uint64_t seed = std::stoull(argv[3]);
    const bool archipelago = std::string(argv[4]) == "islands";
    const int count = argc > 5 ? std::stoi(argv[5]) : 2;
    const int generations = argc > 6 ? std::stoi(argv[6]) : 200;
    const int every = argc > 7 ? std::stoi(argv[7]) : 10;

    const StrokeDataset& dataset = defaultDataset();
    StrokeTypeClassifier classifier = loadStrokeTypeClassifier(strokeTypeClassifierPath(cache));
    const StrokePriors priors =
        measureStrokePriors(dataset, stroke, defaultWritingSetup().mapping.gamma);
    std::vector<Island> islands(archipelago ? static_cast<std::size_t>(count) : 1);
    for (std::size_t i = 0; i < islands.size(); ++i) {
        Island& island = islands[i];
        island.evaluator =
            std::make_unique<StrokeEvaluator>(loadEvaluator(evaluatorPath(cache, stroke)));
        island.writer = makeStrokeWriter(WriterKind::Kinematic);
        island.learner = std::make_unique<StrokeLearner>(
            quickSettings(stroke, seed + kIslandSeedStride * i,
                          archipelago ? generations : count * generations),
            *island.writer, *island.evaluator);
        island.learner->setGuide({&classifier, &priors});
        island.learner->start();
    }
    const auto begin = std::chrono::steady_clock::now();
    for (int g = 1; g <= (archipelago ? generations : count * generations); ++g) {
        for (Island& island : islands) {
            island.learner->step();
        }
        if (archipelago && g % every == 0 && g < generations) {
            migrateAlongRing(islands);
        }
    }
    std::size_t chosen = 0;
    for (std::size_t i = 1; i < islands.size(); ++i) {
        if (islands[i].learner->state().population.bestEverFitness >
            islands[chosen].learner->state().population.bestEverFitness) {
            chosen = i;
        }
    }
    StrokeLearner& learner = *islands[chosen].learner;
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
        {"mode", archipelago ? "islands" : "one"},
        {"islands", archipelago ? count : 1},
        {"generations", learner.state().settings.generations},
        {"migrate_every", archipelago ? every : 0},
        {"fitness", learner.state().population.bestEverFitness},
        {"gallery_quality", quality},
        {"gallery_recognised", recognised},
        {"seconds",
         std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count()},
        {"threads", workerThreadCount()}};
    std::cout << line.dump() << "\n";
    return 0;
}
