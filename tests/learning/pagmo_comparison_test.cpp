// SPDX-License-Identifier: Apache-2.0
// Validation against a real peer: pagmo2's de (variant 7, rand/1/bin) and ours at equal F, Cr,
// Np and evaluation budget, 25 seeds each, on sphere, Rosenbrock, Rastrigin and Ackley in 10 and
// 30 dimensions. Configured as pagmo draws its donors (see DeSettings::donorsExcludeTarget), the
// final best values of the two samples must not differ significantly
// (two-sided Mann–Whitney); a deliberately different configuration must (the test has power).

#include <gtest/gtest.h>

#include <cstdio>
#include <vector>

#include <pagmo/algorithms/de.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>

#include "core/statistics.h"
#include "learning/differential_evolution.h"
#include "learning/test_problems.h"

using namespace calligraphy;

namespace {

constexpr int kSeeds = 25;
constexpr double kF = 0.8, kCr = 0.9;

struct PagmoFixture {
    TestFunction function = TestFunction::Sphere;
    unsigned dimension = 10;
    pagmo::vector_double fitness(const pagmo::vector_double& x) const {
        return {testFunctionValue(function, x)};
    }
    std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
        const DeBounds b = testFunctionBounds(function, dimension);
        return {b.lower, b.upper};
    }
};

int populationFor(unsigned dimension) {
    return dimension <= 10 ? 20 : 40;
}
int generationsFor(unsigned dimension) {
    return dimension <= 10 ? 150 : 200;
}

// Final best objective (minimised) of pagmo's de, Np + Np·G evaluations.
double pagmoBest(TestFunction function, unsigned dimension, unsigned seed) {
    pagmo::problem problem{PagmoFixture{function, dimension}};
    pagmo::population population(
        problem, static_cast<pagmo::population::size_type>(populationFor(dimension)), seed);
    pagmo::algorithm algorithm{
        pagmo::de(static_cast<unsigned>(generationsFor(dimension)), kF, kCr, 7u, 0.0, 0.0, seed)};
    population = algorithm.evolve(population);
    return population.champion_f()[0];
}

double oursBest(TestFunction function, unsigned dimension, std::uint64_t seed, bool likePagmo,
                double cr = kCr) {
    TestProblem problem(function, dimension);
    DeSettings settings;
    settings.F = kF;
    settings.Cr = cr;
    settings.populationSize = populationFor(dimension);
    settings.seed = seed;
    settings.repair = BoundRepair::Resample;  // pagmo's
    settings.donorsExcludeTarget = !likePagmo;
    DePopulation population = initialiseDe(problem, settings);
    evolveDe(problem, settings, population, generationsFor(dimension));
    return -population.bestEverFitness;
}

}  // namespace

TEST(PagmoComparison, FinalBestValuesAgreeWithPagmosDe) {
    std::printf("%-11s %3s %14s %14s %8s\n", "problem", "D", "median ours", "median pagmo", "p");
    for (const TestFunction function : {TestFunction::Sphere, TestFunction::Rosenbrock,
                                        TestFunction::Rastrigin, TestFunction::Ackley}) {
        for (const unsigned dimension : {10u, 30u}) {
            std::vector<double> ours, theirs, eq7;
            for (unsigned seed = 1; seed <= kSeeds; ++seed) {
                ours.push_back(oursBest(function, dimension, 1000 + seed, true));
                eq7.push_back(oursBest(function, dimension, 1000 + seed, false));
                theirs.push_back(pagmoBest(function, dimension, seed));
            }
            const double p = mannWhitneyPValue(ours, theirs);
            // For the record: the paper's Eq. 7 (donors ≠ i) against pagmo, not asserted.
            std::printf("%-11s %3u %14.6g %14.6g %8.3f %14.6g %8.3f\n", testFunctionName(function),
                        dimension, median(ours), median(theirs), p, median(eq7),
                        mannWhitneyPValue(eq7, theirs));
            // 8 comparisons: at α = 0.01 each, a false alarm has under 8 % chance over all; the
            // seeds are fixed, so the outcome is reproducible, not flaky.
            EXPECT_GT(p, 0.01) << testFunctionName(function) << " D=" << dimension;
        }
    }
}

TEST(PagmoComparison, TheComparisonDetectsADifferentAlgorithm) {
    // Cr = 0.1 instead of 0.9 makes DE much better on the separable Rastrigin function; the
    // same test must see it.
    std::vector<double> ours, theirs;
    for (unsigned seed = 1; seed <= kSeeds; ++seed) {
        ours.push_back(oursBest(TestFunction::Rastrigin, 10, 1000 + seed, true, 0.1));
        theirs.push_back(pagmoBest(TestFunction::Rastrigin, 10, seed));
    }
    EXPECT_LT(mannWhitneyPValue(ours, theirs), 0.001)
        << "median ours " << median(ours) << ", pagmo " << median(theirs);
}
