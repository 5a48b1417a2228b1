// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "learning/de_problem.h"

namespace calligraphy {

/// How a mutant component that left the box of Eq. 5 is brought back (the paper is silent).
enum class BoundRepair {
    /// Redraw it uniformly in [lower, upper] — pagmo2's de, so the validation compares like
    /// with like.
    Resample,
    /// Bounce back: uniformly between the target's own component and the violated bound (Price,
    /// Storn & Lampinen 2005, §4.3). Keeps a population that has converged near a bound near
    /// it, which the trajectory model needs (its spreads live near their lower bound).
    BounceBack,
};

/// DE/rand/1/bin (§2.2, Eq. 4–9) settings.
struct DeSettings {
    double F = 0.9;           ///< scale factor of Eq. 7, in (0, 2]; the paper's §4.3 uses 0.9
    double Cr = 0.6;          ///< crossover rate of Eq. 8, in [0, 1]; the paper's §4.3: 0.6
    int populationSize = 60;  ///< Np ≥ 4 (Eq. 7 needs i, r1, r2, r3 distinct)
    std::uint64_t seed = 1;   ///< the run is a function of this seed alone
    BoundRepair repair = BoundRepair::Resample;
    /// Algorithm 1 (lines 12–14) re-evaluates each target on fresh samples every generation
    /// beside its trial, because Eq. 14's fitness is noisy; classic DE keeps the target's old
    /// fitness. True doubles the evaluations per generation (2·Np instead of Np).
    bool reevaluateTargets = false;
    /// Eq. 7 requires r1, r2, r3 to differ from i. pagmo2's de (2.18) draws them from the whole
    /// population, i included; false reproduces that, for the validation against it only.
    bool donorsExcludeTarget = true;
    /// The island model (pagmo2's archipelago with a ring topology in one
    /// population): `islands` sub-populations of Np members each, held one after another in
    /// DePopulation::members. Eq. 7's donors are drawn from the target's own island; every
    /// `migrationInterval` generations the best member of each island replaces the worst of the
    /// next one along the ring when it is better (pagmo2's "fair" replacement). 1 island is
    /// classic DE, draw for draw.
    int islands = 1;
    int migrationInterval = 10;
};

/// Throws std::invalid_argument naming the bad value: F outside (0, 2] or not finite, Cr
/// outside [0, 1], Np < 4, fewer than 1 island or a migration interval below 1.
void checkDeSettings(const DeSettings& settings);

/// The state of a run between generations: everything needed to continue it (a checkpoint).
struct DePopulation {
    int generation = 0;             ///< generations completed (0 = just initialised)
    std::uint64_t evaluations = 0;  ///< fitness evaluations so far
    /// Np target vectors ω_i(g) (Eq. 4) per island, island k's at [k·Np, (k + 1)·Np)
    std::vector<std::vector<double>> members;
    std::vector<double> fitness;   ///< the fitness that decided each member's selection
    std::vector<double> bestEver;  ///< ω_Δ of Algorithm 1
    double bestEverFitness = 0;
    int bestEverGeneration = 0;
};

/// One line of the per-generation log (pagmo2's gen, fevals, best, dx, df, plus what the paper's
/// Fig. 8 plots), computed on the population after selection.
struct DeLogLine {
    int generation = 0;
    std::uint64_t evaluations = 0;
    double best = 0;                    ///< best-ever fitness so far
    double mean = 0, min = 0, max = 0;  ///< of the members' fitness
    /// Mean over dimensions of the members' standard deviation divided by the bound width:
    /// 0 when the population has collapsed to one point, about 0.29 when uniform in the box.
    double spread = 0;
};

/// Eq. 6: Np vectors (per island) uniform in the bounds, evaluated in one batch. Checks the
/// settings and the problem's bounds (std::invalid_argument naming the dimension for lower ≥ upper
/// or a non-finite bound; for a fitness batch of the wrong size or with a NaN).
DePopulation initialiseDe(DeProblem& problem, const DeSettings& settings);

/// One generation: mutation (Eq. 7), crossover (Eq. 8), repair, one fitness batch of the trials
/// of every island (and the targets when reevaluateTargets), greedy selection (Eq. 9), then the
/// migration when the generation is a multiple of the interval. The generation's random numbers
/// come from (seed, generation) alone, so a run resumed from any population continues exactly
/// as if uninterrupted.
DeLogLine evolveDeGeneration(DeProblem& problem, const DeSettings& settings,
                             DePopulation& population);

/// The migration along the ring: the best member of island k (by its current fitness) replaces
/// the worst of island k + 1 (the last island's goes to the first) when it is better; every
/// migrant is chosen before any is placed. Does nothing with one island.
void migrateAlongRing(DePopulation& population, int islands);

/// The log line of a population as it stands (over all its islands).
DeLogLine deLogLine(const DePopulation& population, const DeBounds& bounds);

/// Runs `generations` generations from `population`, calling `onGeneration` (may be empty)
/// after each; it returns false to stop early. Returns the log.
std::vector<DeLogLine> evolveDe(DeProblem& problem, const DeSettings& settings,
                                DePopulation& population, int generations,
                                const std::function<bool(const DeLogLine&)>& onGeneration = {});

}  // namespace calligraphy
