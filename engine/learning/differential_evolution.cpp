// SPDX-License-Identifier: Apache-2.0
#include "learning/differential_evolution.h"

#include <algorithm>

#include <cmath>
#include <stdexcept>
#include <string>

#include "core/random.h"

namespace calligraphy {

namespace {

// The random stream of one generation (0 = initialisation): a function of the seed and the
// generation only, so a resumed run draws exactly what the uninterrupted one drew.
Random generationRandom(const DeSettings& settings, int generation) {
    return Random(mix64(settings.seed) ^
                  mix64(0x6465000000000000ull + static_cast<std::uint64_t>(generation)));
}

void checkBounds(const DeProblem& problem, const DeBounds& bounds) {
    const std::size_t d = problem.dimension();
    if (d == 0) {
        throw std::invalid_argument("The problem's dimension must be at least 1");
    }
    if (bounds.lower.size() != d || bounds.upper.size() != d) {
        throw std::invalid_argument("The bounds have " + std::to_string(bounds.lower.size()) +
                                    " lower and " + std::to_string(bounds.upper.size()) +
                                    " upper values for a problem of dimension " +
                                    std::to_string(d));
    }
    for (std::size_t j = 0; j < d; ++j) {
        if (!std::isfinite(bounds.lower[j]) || !std::isfinite(bounds.upper[j]) ||
            !(bounds.lower[j] < bounds.upper[j])) {
            throw std::invalid_argument("The bounds of dimension " + std::to_string(j) +
                                        " must be finite with lower < upper (got [" +
                                        std::to_string(bounds.lower[j]) + ", " +
                                        std::to_string(bounds.upper[j]) + "])");
        }
    }
}

std::vector<double> evaluate(DeProblem& problem, const std::vector<std::vector<double>>& batch,
                             std::uint64_t seed) {
    std::vector<double> fitness = problem.fitness(batch, seed);
    if (fitness.size() != batch.size()) {
        throw std::invalid_argument("The problem returned " + std::to_string(fitness.size()) +
                                    " fitness values for " + std::to_string(batch.size()) +
                                    " candidates");
    }
    for (std::size_t k = 0; k < fitness.size(); ++k) {
        if (std::isnan(fitness[k])) {
            throw std::invalid_argument("The problem returned NaN fitness for candidate " +
                                        std::to_string(k));
        }
    }
    return fitness;
}

// Eq. 7's r1, r2, r3 from the island [first, first + np): distinct, and all different from i
// (Np ≥ 4 guarantees they exist) unless `excludeTarget` is false (pagmo2's way: i may be one of
// them).
void drawDistinct(Random& random, std::size_t first, std::size_t np, std::size_t i,
                  bool excludeTarget, std::size_t (&r)[3]) {
    for (int k = 0; k < 3; ++k) {
        for (;;) {
            const std::size_t candidate = first + static_cast<std::size_t>(random.below(np));
            bool used = excludeTarget && candidate == i;
            for (int m = 0; m < k; ++m) {
                used = used || candidate == r[m];
            }
            if (!used) {
                r[k] = candidate;
                break;
            }
        }
    }
}

double repair(double value, double target, double lower, double upper, BoundRepair how,
              Random& random) {
    if (value >= lower && value <= upper) {
        return value;
    }
    if (how == BoundRepair::Resample) {
        return random.uniform(lower, upper);
    }
    const double bound = value < lower ? lower : upper;
    return target + random.uniform() * (bound - target);
}

}  // namespace

void checkDeSettings(const DeSettings& settings) {
    if (!std::isfinite(settings.F) || settings.F <= 0.0 || settings.F > 2.0) {
        throw std::invalid_argument("The scale factor F must be in (0, 2] (got " +
                                    std::to_string(settings.F) + ")");
    }
    if (!std::isfinite(settings.Cr) || settings.Cr < 0.0 || settings.Cr > 1.0) {
        throw std::invalid_argument("The crossover rate Cr must be in [0, 1] (got " +
                                    std::to_string(settings.Cr) + ")");
    }
    if (settings.populationSize < 4) {
        throw std::invalid_argument(
            "The population size Np must be at least 4 for DE/rand/1 (got " +
            std::to_string(settings.populationSize) + ")");
    }
    if (settings.islands < 1) {
        throw std::invalid_argument("The number of islands must be at least 1 (got " +
                                    std::to_string(settings.islands) + ")");
    }
    if (settings.migrationInterval < 1) {
        throw std::invalid_argument("The migration interval must be at least 1 generation (got " +
                                    std::to_string(settings.migrationInterval) + ")");
    }
}

void migrateAlongRing(DePopulation& population, int islands) {
    if (islands <= 1) {
        return;
    }
    const std::size_t count = static_cast<std::size_t>(islands);
    const std::size_t np = population.members.size() / count;
    std::vector<std::size_t> best(count), worst(count);
    for (std::size_t k = 0; k < count; ++k) {
        const auto first = population.fitness.begin() + static_cast<std::ptrdiff_t>(k * np);
        const auto last = first + static_cast<std::ptrdiff_t>(np);
        best[k] =
            static_cast<std::size_t>(std::max_element(first, last) - population.fitness.begin());
        worst[k] =
            static_cast<std::size_t>(std::min_element(first, last) - population.fitness.begin());
    }
    std::vector<std::vector<double>> migrants;
    std::vector<double> migrantFitness;
    for (std::size_t k = 0; k < count; ++k) {
        migrants.push_back(population.members[best[k]]);
        migrantFitness.push_back(population.fitness[best[k]]);
    }
    for (std::size_t k = 0; k < count; ++k) {
        const std::size_t from = (k + count - 1) % count;
        if (migrantFitness[from] > population.fitness[worst[k]]) {
            population.members[worst[k]] = migrants[from];
            population.fitness[worst[k]] = migrantFitness[from];
        }
    }
}

DeLogLine deLogLine(const DePopulation& population, const DeBounds& bounds) {
    DeLogLine line;
    line.generation = population.generation;
    line.evaluations = population.evaluations;
    line.best = population.bestEverFitness;
    const std::size_t np = population.members.size();
    if (np == 0) {
        return line;
    }
    line.min = line.max = population.fitness[0];
    double sum = 0;
    for (const double f : population.fitness) {
        sum += f;
        line.min = std::min(line.min, f);
        line.max = std::max(line.max, f);
    }
    line.mean = sum / static_cast<double>(np);
    const std::size_t d = population.members[0].size();
    double spread = 0;
    for (std::size_t j = 0; j < d; ++j) {
        double m = 0, m2 = 0;
        for (const auto& member : population.members) {
            m += member[j];
        }
        m /= static_cast<double>(np);
        for (const auto& member : population.members) {
            m2 += (member[j] - m) * (member[j] - m);
        }
        spread += std::sqrt(m2 / static_cast<double>(np)) / (bounds.upper[j] - bounds.lower[j]);
    }
    line.spread = spread / static_cast<double>(d);
    return line;
}

DePopulation initialiseDe(DeProblem& problem, const DeSettings& settings) {
    checkDeSettings(settings);
    const DeBounds bounds = problem.bounds();
    checkBounds(problem, bounds);
    const std::size_t d = problem.dimension();
    const std::size_t np = static_cast<std::size_t>(settings.populationSize) *
                           static_cast<std::size_t>(settings.islands);
    Random random = generationRandom(settings, 0);
    DePopulation population;
    population.members.assign(np, std::vector<double>(d));
    for (auto& member : population.members) {
        if (problem.drawsInitialMembers()) {
            member = problem.initialMember(random);
            for (std::size_t j = 0; j < d; ++j) {
                member[j] = std::clamp(member[j], bounds.lower[j], bounds.upper[j]);
            }
            continue;
        }
        for (std::size_t j = 0; j < d; ++j) {  // Eq. 6
            member[j] = bounds.lower[j] + random.uniform() * (bounds.upper[j] - bounds.lower[j]);
        }
    }
    population.fitness = evaluate(problem, population.members, random.next());
    population.evaluations = np;
    std::size_t best = 0;
    for (std::size_t i = 1; i < np; ++i) {
        if (population.fitness[i] > population.fitness[best]) {
            best = i;
        }
    }
    population.bestEver = population.members[best];
    population.bestEverFitness = population.fitness[best];
    problem.onNewBest(best);
    return population;
}

DeLogLine evolveDeGeneration(DeProblem& problem, const DeSettings& settings,
                             DePopulation& population) {
    checkDeSettings(settings);
    const DeBounds bounds = problem.bounds();
    const std::size_t d = problem.dimension();
    const std::size_t np = population.members.size();
    const std::size_t islandSize = static_cast<std::size_t>(settings.populationSize);
    if (np != islandSize * static_cast<std::size_t>(settings.islands) ||
        population.fitness.size() != np) {
        throw std::invalid_argument(
            "The population holds " + std::to_string(np) +
            " members for Np = " + std::to_string(settings.populationSize) +
            (settings.islands > 1 ? " on " + std::to_string(settings.islands) + " islands" : ""));
    }
    Random random = generationRandom(settings, population.generation + 1);

    std::vector<std::vector<double>> batch(np, std::vector<double>(d));
    for (std::size_t i = 0; i < np; ++i) {
        std::size_t r[3];
        drawDistinct(random, i - i % islandSize, islandSize, i, settings.donorsExcludeTarget, r);
        const auto& target = population.members[i];
        const auto& a = population.members[r[0]];
        const auto& b = population.members[r[1]];
        const auto& c = population.members[r[2]];
        // Eq. 8, with the printed typos fixed: j_rand is drawn from the D dimensions (the text
        // says 1…Np), and a component not crossed over is the TARGET's, ω_{j,i}(g) (the text
        // says u_{j,i}(g), the offspring being defined).
        const std::size_t jRand = static_cast<std::size_t>(random.below(d));
        std::vector<double>& trial = batch[i];
        for (std::size_t j = 0; j < d; ++j) {
            if (random.uniform() <= settings.Cr || j == jRand) {
                const double mutant = a[j] + settings.F * (b[j] - c[j]);  // Eq. 7
                trial[j] = repair(mutant, target[j], bounds.lower[j], bounds.upper[j],
                                  settings.repair, random);
            } else {
                trial[j] = target[j];
            }
        }
    }
    if (settings.reevaluateTargets) {
        batch.insert(batch.end(), population.members.begin(), population.members.end());
    }
    const std::vector<double> fitness = evaluate(problem, batch, random.next());
    population.evaluations += batch.size();

    std::size_t newBest = np;  // none
    for (std::size_t i = 0; i < np; ++i) {
        const double targetFitness =
            settings.reevaluateTargets ? fitness[np + i] : population.fitness[i];
        if (fitness[i] >= targetFitness) {  // Eq. 9 (maximising)
            population.members[i] = batch[i];
            population.fitness[i] = fitness[i];
            // Algorithm 1, lines 16–18: only a winning trial can become the best-ever model.
            if (fitness[i] > population.bestEverFitness &&
                (newBest == np || fitness[i] > fitness[newBest])) {
                newBest = i;
            }
        } else {
            population.fitness[i] = targetFitness;
        }
    }
    ++population.generation;
    if (newBest != np) {
        population.bestEver = batch[newBest];
        population.bestEverFitness = fitness[newBest];
        population.bestEverGeneration = population.generation;
        problem.onNewBest(newBest);
    }
    if (population.generation % settings.migrationInterval == 0) {
        migrateAlongRing(population, settings.islands);
    }
    return deLogLine(population, bounds);
}

std::vector<DeLogLine> evolveDe(DeProblem& problem, const DeSettings& settings,
                                DePopulation& population, int generations,
                                const std::function<bool(const DeLogLine&)>& onGeneration) {
    std::vector<DeLogLine> log;
    for (int g = 0; g < generations; ++g) {
        log.push_back(evolveDeGeneration(problem, settings, population));
        if (onGeneration && !onGeneration(log.back())) {
            break;
        }
    }
    return log;
}

}  // namespace calligraphy
