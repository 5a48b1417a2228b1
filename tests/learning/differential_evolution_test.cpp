// SPDX-License-Identifier: Apache-2.0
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

namespace {

// One dimension, a flat fitness (every trial wins), and an initial population whose first half
// lies in [0, 1] and second half in [10, 11]: DE/rand/1 keeps the halves apart only when each
// trial's donors come from its own half.
class TwoRegions : public DeProblem {
  public:
    explicit TwoRegions(std::size_t half) : half_(half) {}
    std::size_t dimension() const override { return 1; }
    DeBounds bounds() const override { return {{-20.0}, {30.0}}; }
    std::vector<double> fitness(const std::vector<std::vector<double>>& candidates,
                                std::uint64_t) override {
        return std::vector<double>(candidates.size(), 0.0);
    }
    bool drawsInitialMembers() const override { return true; }
    std::vector<double> initialMember(Random& random) const override {
        const double offset = drawn_++ < half_ ? 0.0 : 10.0;
        return {offset + random.uniform()};
    }

  private:
    std::size_t half_;
    mutable std::size_t drawn_ = 0;
};

DeSettings islandSettings(int islands, int interval) {
    DeSettings s = settings(5);
    s.F = 0.5;
    s.Cr = 1.0;
    s.populationSize = 8;
    s.islands = islands;
    s.migrationInterval = interval;
    return s;
}

}  // namespace

TEST(DifferentialEvolution, IslandsDrawTheirDonorsFromThemselves) {
    TwoRegions twoIslands(8);
    const DeSettings s = islandSettings(2, 1000);  // no migration within the run
    DePopulation population = initialiseDe(twoIslands, s);
    ASSERT_EQ(population.members.size(), 16u);
    evolveDe(twoIslands, s, population, 3);
    for (std::size_t i = 0; i < 16; ++i) {
        // From [0, 1], three generations of a + 0.5·(b − c) stay within [−3.5, 4.5] (the width
        // doubles each time); a donor from the other island would throw a member across.
        if (i < 8) {
            EXPECT_LT(population.members[i][0], 5.0) << "member " << i;
        } else {
            EXPECT_GT(population.members[i][0], 5.0) << "member " << i;
        }
    }
    // The same sixteen members as one population mix within the same three generations.
    TwoRegions onePopulation(8);
    DeSettings one = islandSettings(1, 1000);
    one.populationSize = 16;
    DePopulation mixed = initialiseDe(onePopulation, one);
    evolveDe(onePopulation, one, mixed, 3);
    int crossed = 0;
    for (std::size_t i = 0; i < 8; ++i) {
        crossed += mixed.members[i][0] > 5.0 ? 1 : 0;
    }
    EXPECT_GT(crossed, 0) << "the control should mix, or the test shows nothing";
}

TEST(DifferentialEvolution, MigrationMovesEachIslandsBestToTheNextIslandsWorst) {
    DePopulation p;
    for (int i = 0; i < 12; ++i) {
        p.members.push_back({static_cast<double>(i)});
    }
    // Island 0: members 0–3, best 2 (0.9), worst 0 (0.1). Island 1: 4–7, best 5 (0.5), worst 7
    // (0.2). Island 2: 8–11, best 11 (0.95), worst 9 (0.6).
    p.fitness = {0.1, 0.3, 0.9, 0.2, 0.4, 0.5, 0.3, 0.2, 0.7, 0.6, 0.8, 0.95};
    migrateAlongRing(p, 3);
    // Island 0's best replaces island 1's worst, island 1's best (0.5) does not beat island 2's
    // worst (0.6), island 2's best replaces island 0's worst: chosen before any is placed.
    EXPECT_EQ(p.members[7][0], 2.0);
    EXPECT_EQ(p.fitness[7], 0.9);
    EXPECT_EQ(p.members[9][0], 9.0);
    EXPECT_EQ(p.fitness[9], 0.6);
    EXPECT_EQ(p.members[0][0], 11.0);
    EXPECT_EQ(p.fitness[0], 0.95);
    const DePopulation before = p;
    migrateAlongRing(p, 1);  // one island: nothing to migrate
    EXPECT_EQ(p.members, before.members);
}

TEST(DifferentialEvolution, IslandsMigrateOnScheduleAndResumeExactly) {
    DeSettings s = islandSettings(3, 4);
    s.Cr = 0.9;
    s.reevaluateTargets = true;
    NoisySphere a, b;
    DePopulation whole = initialiseDe(a, s);
    ASSERT_EQ(whole.members.size(), 24u);
    evolveDe(a, s, whole, 11);
    DePopulation part = initialiseDe(b, s);
    evolveDe(b, s, part, 6);  // stops between the migrations after generations 4 and 8
    evolveDe(b, s, part, 5);
    EXPECT_EQ(part.members, whole.members);
    EXPECT_EQ(part.fitness, whole.fitness);
    EXPECT_EQ(part.bestEver, whole.bestEver);

    // Refused by name: no island, no interval, a population of the wrong size.
    DeSettings bad = s;
    bad.islands = 0;
    EXPECT_THROW(initialiseDe(a, bad), std::invalid_argument);
    bad = s;
    bad.migrationInterval = 0;
    EXPECT_THROW(evolveDeGeneration(a, bad, whole), std::invalid_argument);
    bad = s;
    bad.islands = 2;
    try {
        evolveDeGeneration(a, bad, whole);
        FAIL() << "24 members accepted for 2 islands of 8";
    } catch (const std::invalid_argument& error) {
        EXPECT_NE(std::string(error.what()).find("on 2 islands"), std::string::npos)
            << error.what();
    }
}
