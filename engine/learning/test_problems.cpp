// SPDX-License-Identifier: Apache-2.0
#include "learning/test_problems.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace calligraphy {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

const char* testFunctionName(TestFunction function) {
    switch (function) {
        case TestFunction::Sphere:
            return "sphere";
        case TestFunction::Rosenbrock:
            return "rosenbrock";
        case TestFunction::Rastrigin:
            return "rastrigin";
        case TestFunction::Ackley:
            return "ackley";
    }
    return "?";
}

double testFunctionValue(TestFunction function, const std::vector<double>& x) {
    const std::size_t d = x.size();
    double value = 0;
    switch (function) {
        case TestFunction::Sphere:
            for (const double v : x) {
                value += v * v;
            }
            return value;
        case TestFunction::Rosenbrock:
            for (std::size_t j = 0; j + 1 < d; ++j) {
                const double a = x[j + 1] - x[j] * x[j];
                const double b = 1.0 - x[j];
                value += 100.0 * a * a + b * b;
            }
            return value;
        case TestFunction::Rastrigin:
            value = 10.0 * static_cast<double>(d);
            for (const double v : x) {
                value += v * v - 10.0 * std::cos(2.0 * kPi * v);
            }
            return value;
        case TestFunction::Ackley: {
            double squares = 0, cosines = 0;
            for (const double v : x) {
                squares += v * v;
                cosines += std::cos(2.0 * kPi * v);
            }
            const double n = static_cast<double>(d);
            return -20.0 * std::exp(-0.2 * std::sqrt(squares / n)) - std::exp(cosines / n) + 20.0 +
                   std::exp(1.0);
        }
    }
    return value;
}

DeBounds testFunctionBounds(TestFunction function, std::size_t dimension) {
    double lower = -5.12, upper = 5.12;
    if (function == TestFunction::Rosenbrock) {
        lower = -5;
        upper = 10;
    } else if (function == TestFunction::Ackley) {
        lower = -15;
        upper = 30;
    }
    return {std::vector<double>(dimension, lower), std::vector<double>(dimension, upper)};
}

TestProblem::TestProblem(TestFunction function, std::size_t dimension)
    : function_(function), dimension_(dimension) {
    const std::size_t minimum = function == TestFunction::Rosenbrock ? 2 : 1;
    if (dimension < minimum) {
        throw std::invalid_argument(std::string("The ") + testFunctionName(function) +
                                    " problem needs dimension ≥ " + std::to_string(minimum) +
                                    " (got " + std::to_string(dimension) + ")");
    }
}

std::vector<double> TestProblem::fitness(const std::vector<std::vector<double>>& candidates,
                                         std::uint64_t /*seed: deterministic problem*/) {
    std::vector<double> values;
    values.reserve(candidates.size());
    for (const auto& x : candidates) {
        values.push_back(-testFunctionValue(function_, x));
    }
    return values;
}

}  // namespace calligraphy
