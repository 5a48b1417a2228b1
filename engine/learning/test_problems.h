// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <string>

#include "learning/de_problem.h"

namespace calligraphy {

/// The classic benchmark functions, shipped as fixtures (pagmo2's habit) for validating the DE
/// and for the benchmarks. Each returns the NEGATED objective (DeProblem maximises), so the
/// optimum fitness is 0 for all four.
enum class TestFunction {
    Sphere,      ///< Σ x², box [-5.12, 5.12], optimum 0 at 0
    Rosenbrock,  ///< Σ 100(x_{j+1} − x_j²)² + (1 − x_j)², box [-5, 10], optimum 0 at 1; D ≥ 2
    Rastrigin,  ///< 10D + Σ x² − 10 cos 2πx, box [-5.12, 5.12], optimum 0 at 0
    Ackley,  ///< −20 e^{−0.2 √(Σx²/D)} − e^{Σcos 2πx / D} + 20 + e, box [-15, 30], optimum 0 at 0
};

/// "sphere", "rosenbrock", "rastrigin", "ackley".
const char* testFunctionName(TestFunction function);

/// The objective (to minimise) of a point; any size ≥ 1 (≥ 2 for Rosenbrock).
double testFunctionValue(TestFunction function, const std::vector<double>& x);

/// The bounds above, as pagmo2's problems use them (so the comparison is like for like).
DeBounds testFunctionBounds(TestFunction function, std::size_t dimension);

/// A test function as a DE problem (fitness = −objective). Counts the evaluations it served.
class TestProblem : public DeProblem {
  public:
    /// std::invalid_argument for dimension 0 (or 1 for Rosenbrock).
    TestProblem(TestFunction function, std::size_t dimension);
    std::size_t dimension() const override { return dimension_; }
    DeBounds bounds() const override { return testFunctionBounds(function_, dimension_); }
    std::vector<double> fitness(const std::vector<std::vector<double>>& candidates,
                                std::uint64_t seed) override;

  private:
    TestFunction function_;
    std::size_t dimension_;
};

}  // namespace calligraphy
