// DE/rand/1/bin (Eq. 4–9): convergence on a known optimum, bounds, determinism, resume and
// preconditions.

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "core/random.h"
#include "learning/differential_evolution.h"
#include "learning/test_problems.h"

using namespace calligraphy;

namespace {

// A problem whose optimum lies outside its box: the best fitness is at a corner, and any
// component that escaped the bounds would be caught.
class OutsideOptimum : public DeProblem {
  public:
    std::size_t dimension() const override { return 5; }
    DeBounds bounds() const override {
        return {std::vector<double>(5, -1.0), std::vector<double>{0.5, 0.5, 0.5, 0.5, 0.5}};
    }
    std::vector<double> fitness(const std::vector<std::vector<double>>& candidates,
                                std::uint64_t) override {
        std::vector<double> values;
        for (const auto& x : candidates) {
            double sum = 0;
            for (std::size_t j = 0; j < x.size(); ++j) {
                EXPECT_GE(x[j], -1.0);
                EXPECT_LE(x[j], 0.5);
                sum -= (x[j] - 3.0) * (x[j] - 3.0);
            }
            values.push_back(sum);
            ++seen;
        }
        return values;
    }
    std::size_t seen = 0;
};

// A noisy fitness: the batch seed must make it reproducible.
class NoisySphere : public DeProblem {
  public:
    std::size_t dimension() const override { return 4; }
    DeBounds bounds() const override {
        return {std::vector<double>(4, -2.0), std::vector<double>(4, 2.0)};
    }
    std::vector<double> fitness(const std::vector<std::vector<double>>& candidates,
                                std::uint64_t seed) override {
        std::vector<double> values;
        for (std::size_t k = 0; k < candidates.size(); ++k) {
            Random noise(seed + k);
            values.push_back(-testFunctionValue(TestFunction::Sphere, candidates[k]) +
                             0.01 * noise.normal());
        }
        return values;
    }
};

DeSettings settings(std::uint64_t seed) {
    DeSettings s;
    s.F = 0.8;
    s.Cr = 0.9;
    s.populationSize = 20;
    s.seed = seed;
    return s;
}

}  // namespace

TEST(DifferentialEvolution, SphereConvergesToItsOptimum) {
    TestProblem sphere(TestFunction::Sphere, 10);
    DePopulation population = initialiseDe(sphere, settings(3));
    const double initialBest = population.bestEverFitness;
    const auto log = evolveDe(sphere, settings(3), population, 400);
    ASSERT_EQ(log.size(), 400u);
    EXPECT_LT(initialBest, -1.0);
    EXPECT_GT(population.bestEverFitness, -1e-4);
    EXPECT_EQ(population.evaluations, 20u + 400u * 20u);
    EXPECT_EQ(log.back().evaluations, population.evaluations);
    // The log's figures are consistent with the population.
    EXPECT_LE(log.back().min, log.back().mean);
    EXPECT_LE(log.back().mean, log.back().max);
    EXPECT_DOUBLE_EQ(log.back().best, population.bestEverFitness);
    EXPECT_LT(log.back().spread, log.front().spread);
    // Greedy selection never loses the best (noise-free fitness).
    for (std::size_t g = 1; g < log.size(); ++g) {
        EXPECT_GE(log[g].max, log[g - 1].max);
    }
}

TEST(DifferentialEvolution, NeverLeavesTheBoundsWithEitherRepair) {
    for (const BoundRepair repair : {BoundRepair::Resample, BoundRepair::BounceBack}) {
        OutsideOptimum problem;
        DeSettings s = settings(5);
        s.repair = repair;
        s.F = 1.5;  // large steps: many mutants leave the box
        DePopulation population = initialiseDe(problem, s);
        evolveDe(problem, s, population, 300);
        for (const auto& member : population.members) {
            for (const double v : member) {
                EXPECT_GE(v, -1.0);
                EXPECT_LE(v, 0.5);
            }
        }
        // It pushes to the corner nearest the outside optimum.
        for (const double v : population.bestEver) {
            EXPECT_NEAR(v, 0.5, 0.05);
        }
        EXPECT_EQ(problem.seen, population.evaluations);
    }
}

TEST(DifferentialEvolution, OneSeedGivesIdenticalLogs) {
    for (const bool reevaluate : {false, true}) {
        DeSettings s = settings(11);
        s.reevaluateTargets = reevaluate;
        NoisySphere a, b;
        DePopulation pa = initialiseDe(a, s), pb = initialiseDe(b, s);
        const auto la = evolveDe(a, s, pa, 50);
        const auto lb = evolveDe(b, s, pb, 50);
        ASSERT_EQ(la.size(), lb.size());
        for (std::size_t g = 0; g < la.size(); ++g) {
            EXPECT_EQ(la[g].best, lb[g].best);
            EXPECT_EQ(la[g].mean, lb[g].mean);
            EXPECT_EQ(la[g].spread, lb[g].spread);
        }
        EXPECT_EQ(pa.members, pb.members);
        // Another seed goes elsewhere.
        s.seed = 12;
        NoisySphere c;
        DePopulation pc = initialiseDe(c, s);
        evolveDe(c, s, pc, 50);
        EXPECT_NE(pc.members, pa.members);
        // Re-evaluating targets doubles the evaluations per generation (Algorithm 1).
        EXPECT_EQ(pa.evaluations, 20u + 50u * (reevaluate ? 40u : 20u));
    }
}

TEST(DifferentialEvolution, AResumedRunEndsWhereTheUninterruptedOneDoes) {
    DeSettings s = settings(21);
    s.reevaluateTargets = true;
    NoisySphere a, b;
    DePopulation whole = initialiseDe(a, s);
    evolveDe(a, s, whole, 60);
    DePopulation part = initialiseDe(b, s);
    evolveDe(b, s, part, 25);
    DePopulation copy = part;  // what a checkpoint holds
    NoisySphere c;
    evolveDe(c, s, copy, 35);
    EXPECT_EQ(copy.members, whole.members);
    EXPECT_EQ(copy.fitness, whole.fitness);
    EXPECT_EQ(copy.bestEver, whole.bestEver);
    EXPECT_EQ(copy.evaluations, whole.evaluations);
}

TEST(DifferentialEvolution, PreconditionsNameTheBadValue) {
    TestProblem sphere(TestFunction::Sphere, 3);
    const auto message = [&](DeSettings s) {
        try {
            initialiseDe(sphere, s);
        } catch (const std::invalid_argument& error) {
            return std::string(error.what());
        }
        return std::string("no error");
    };
    DeSettings s = settings(1);
    s.populationSize = 3;
    EXPECT_NE(message(s).find("Np must be at least 4 for DE/rand/1 (got 3)"), std::string::npos);
    s = settings(1);
    s.F = 0;
    EXPECT_NE(message(s).find("scale factor F"), std::string::npos);
    s.F = std::nan("");
    EXPECT_NE(message(s).find("scale factor F"), std::string::npos);
    s = settings(1);
    s.Cr = 1.5;
    EXPECT_NE(message(s).find("crossover rate Cr must be in [0, 1] (got 1.5"), std::string::npos);
    EXPECT_THROW(TestProblem(TestFunction::Rosenbrock, 1), std::invalid_argument);

    class BadBounds : public NoisySphere {
        DeBounds bounds() const override {
            return {std::vector<double>(4, 1.0), std::vector<double>{2, 2, 1, 2}};
        }
    } bad;
    try {
        initialiseDe(bad, settings(1));
        FAIL() << "empty bounds accepted";
    } catch (const std::invalid_argument& error) {
        EXPECT_NE(std::string(error.what()).find("dimension 2"), std::string::npos) << error.what();
    }
}

TEST(DifferentialEvolution, TestFunctionsHaveTheirKnownOptima) {
    for (const TestFunction f :
         {TestFunction::Sphere, TestFunction::Rastrigin, TestFunction::Ackley}) {
        EXPECT_NEAR(testFunctionValue(f, std::vector<double>(7, 0.0)), 0.0, 1e-12)
            << testFunctionName(f);
        EXPECT_GT(testFunctionValue(f, std::vector<double>(7, 0.5)), 0.1) << testFunctionName(f);
    }
    EXPECT_EQ(testFunctionValue(TestFunction::Rosenbrock, std::vector<double>(7, 1.0)), 0.0);
    EXPECT_DOUBLE_EQ(testFunctionValue(TestFunction::Rosenbrock, {0.0, 0.0}), 1.0);
    EXPECT_NEAR(testFunctionValue(TestFunction::Rastrigin, {1.0}), 1.0, 1e-12);
}
