// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/random.h"

namespace calligraphy {

/// The box of Eq. 5: lower[j] ≤ ω_j ≤ upper[j] for every dimension j. (Eq. 5 prints strict
/// inequalities; a closed box is what initialisation and repair can guarantee in floating
/// point, and what pagmo2 uses too.)
struct DeBounds {
    std::vector<double> lower;
    std::vector<double> upper;
};

/// A problem for differential evolution (pagmo2's shape: a dimension, bounds and a fitness),
/// except that fitness is asked for a whole batch of vectors at once, so an expensive fitness
/// (the robot writing and the evaluator scoring, Eq. 14) can batch and parallelise.
///
/// Fitness is MAXIMISED (Eq. 9 keeps the higher-scoring vector); a minimisation problem returns
/// the negated objective.
class DeProblem {
  public:
    virtual ~DeProblem() = default;
    virtual std::size_t dimension() const = 0;
    /// Finite, with lower[j] < upper[j]; sizes equal to dimension().
    virtual DeBounds bounds() const = 0;
    /// The fitness of each candidate, in order. Every candidate lies within bounds(). `seed` is
    /// drawn by the algorithm for this batch: a noisy fitness (Eq. 14 samples strokes) must take
    /// all its randomness from it (and the candidate's index), never from a global source, so a
    /// run is a function of the algorithm's seed alone.
    virtual std::vector<double> fitness(const std::vector<std::vector<double>>& candidates,
                                        std::uint64_t seed) = 0;
    /// Called after a batch when its candidate `index` became the best-ever vector (Algorithm 1,
    /// lines 16–18: the problem may keep what it produced for it, e.g. the written strokes).
    virtual void onNewBest(std::size_t /*index*/) {}
    /// Whether the problem draws the initial population itself (initialMember) instead of Eq. 6's
    /// uniform draw over the box — a prior on where good vectors lie. Its members must lie within
    /// bounds() and come from `random` alone (determinism).
    virtual bool drawsInitialMembers() const { return false; }
    virtual std::vector<double> initialMember(Random& /*random*/) const { return {}; }
};

}  // namespace calligraphy
