// SPDX-License-Identifier: Apache-2.0
#include "learning/path_genome.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace calligraphy {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr std::uint64_t kSpreadEstimateSeed = 0x5EED'5A7Au;
constexpr int kSpreadEstimateSamples = 256;

PathGenomeLayout layoutFor(int points) {
    pathGenomeDimension(points);  // checks T
    return PathGenomeLayout{static_cast<std::size_t>(points)};
}

}  // namespace

double pathPressureFloor(std::size_t t, std::size_t points) {
    return t == 0 || t + 1 >= points ? 0.0 : kMinInnerPressure;
}

std::size_t pathGenomeDimension(int points) {
    if (points < 2) {
        throw std::invalid_argument("A path trajectory model needs T ≥ 2 points (got " +
                                    std::to_string(points) + ")");
    }
    return 6u * static_cast<std::size_t>(points);
}

DeBounds pathGenomeBounds(int points, double box, const std::vector<HeadingRange>& headings) {
    if (!(box > 0 && box <= 1)) {
        throw std::invalid_argument("the trajectory box must be in (0, 1] (got " +
                                    std::to_string(box) + ")");
    }
    const PathGenomeLayout layout = layoutFor(points);
    if (!headings.empty() && headings.size() + 1 != layout.points) {
        throw std::invalid_argument("a path model of " + std::to_string(points) + " points has " +
                                    std::to_string(points - 1) + " heading ranges (got " +
                                    std::to_string(headings.size()) + ")");
    }
    for (const HeadingRange& range : headings) {
        if (!(range.low <= range.high && range.high - range.low <= 2 * kPi + 1e-9 &&
              range.low >= -2 * kPi - 1e-9 && range.high <= 2 * kPi + 1e-9)) {
            throw std::invalid_argument(
                "a heading range must be an interval of at most one "
                "turn within [−2π, 2π]");
        }
    }
    const std::size_t half = layout.half();
    DeBounds bounds{std::vector<double>(2 * half, 0.0), std::vector<double>(2 * half, 0.0)};
    const auto set = [&](std::size_t i, double lower, double upper, double spread) {
        bounds.lower[i] = lower;
        bounds.upper[i] = upper;
        bounds.upper[half + i] = spread;
    };
    set(layout.startX(), 0, box, kMaxPathSpread * box);
    set(layout.startY(), 0, box, kMaxPathSpread * box);
    for (std::size_t s = 0; s + 1 < layout.points; ++s) {
        const HeadingRange range = headings.empty() ? HeadingRange{-2 * kPi, 2 * kPi} : headings[s];
        set(layout.heading(s), range.low, range.high, kMaxAngleSpread);
        set(layout.length(s), 0, box, kMaxPathSpread * box);
    }
    for (std::size_t t = 0; t < layout.points; ++t) {
        set(layout.pressure(t), pathPressureFloor(t, layout.points), kMaxPressure,
            kMaxPathPressureSpread);
    }
    return bounds;
}

std::vector<TrajectoryPoint> pathGenomePoints(const std::vector<double>& values, std::size_t offset,
                                              int points) {
    const PathGenomeLayout layout = layoutFor(points);
    const auto value = [&](std::size_t i) { return values.at(offset + i); };
    std::vector<TrajectoryPoint> path;
    path.push_back({value(layout.startX()), value(layout.startY()), value(layout.pressure(0))});
    for (std::size_t t = 1; t < layout.points; ++t) {
        const double heading = value(layout.heading(t - 1));
        const double step = value(layout.length(t - 1));
        const TrajectoryPoint& last = path.back();
        path.push_back({last.x + step * std::cos(heading), last.y + step * std::sin(heading),
                        value(layout.pressure(t))});
    }
    return path;
}

StrokeTrajectory samplePathGenome(const std::vector<double>& omega, PointOrder order,
                                  Random& random) {
    if (omega.size() % 6 != 0) {
        throw std::invalid_argument("A path trajectory model has 6T values (got " +
                                    std::to_string(omega.size()) + ")");
    }
    const int points = static_cast<int>(omega.size() / 6);
    const PathGenomeLayout layout = layoutFor(points);
    const std::size_t half = layout.half();
    std::vector<double> drawn(half);
    for (std::size_t i = 0; i < half; ++i) {
        drawn[i] = omega[i] + omega[half + i] * random.normal();
    }
    for (std::size_t s = 0; s + 1 < layout.points; ++s) {
        drawn[layout.length(s)] = std::max(0.0, drawn[layout.length(s)]);
    }
    StrokeTrajectory trajectory;
    trajectory.order = order;
    for (TrajectoryPoint p : pathGenomePoints(drawn, 0, points)) {
        p.x = std::clamp(p.x, 0.0, 1.0);
        p.y = std::clamp(p.y, 0.0, 1.0);
        p.pressure = std::clamp(
            p.pressure, pathPressureFloor(trajectory.points.size(), layout.points), kMaxPressure);
        trajectory.points.push_back(p);
    }
    return trajectory;
}

std::vector<TrajectoryPoint> pathGenomePointSpread(const std::vector<double>& omega) {
    Random random(kSpreadEstimateSeed);
    const std::size_t points = omega.size() / 6;
    std::vector<TrajectoryPoint> sum(points), squares(points);
    for (int n = 0; n < kSpreadEstimateSamples; ++n) {
        const StrokeTrajectory sample = samplePathGenome(omega, PointOrder::AsGiven, random);
        for (std::size_t t = 0; t < points; ++t) {
            const TrajectoryPoint& p = sample.points[t];
            sum[t] = {sum[t].x + p.x, sum[t].y + p.y, sum[t].pressure + p.pressure};
            squares[t] = {squares[t].x + p.x * p.x, squares[t].y + p.y * p.y,
                          squares[t].pressure + p.pressure * p.pressure};
        }
    }
    const double n = kSpreadEstimateSamples;
    const auto deviation = [n](double s, double q) {
        return std::sqrt(std::max(0.0, q / n - (s / n) * (s / n)));
    };
    std::vector<TrajectoryPoint> spread;
    for (std::size_t t = 0; t < points; ++t) {
        spread.push_back({deviation(sum[t].x, squares[t].x), deviation(sum[t].y, squares[t].y),
                          deviation(sum[t].pressure, squares[t].pressure)});
    }
    return spread;
}

std::vector<double> randomPathGenome(int points, double box, double lowLength, Random& random) {
    return randomPathGenome(points, pathGenomeBounds(points, box), lowLength, random);
}

std::vector<double> randomPathGenome(int points, const DeBounds& bounds, double lowLength,
                                     Random& random) {
    const PathGenomeLayout layout = layoutFor(points);
    const std::size_t half = layout.half();
    if (bounds.lower.size() != 2 * half) {
        throw std::invalid_argument("the bounds are not those of a path model of " +
                                    std::to_string(points) + " points");
    }
    const double box = bounds.upper[layout.startX()];
    std::vector<double> omega(2 * half, 0.0);
    const double length = random.uniform(std::min(lowLength, box), box);
    std::vector<double> shares;
    double shareSum = 0;
    for (std::size_t s = 0; s + 1 < layout.points; ++s) {
        shares.push_back(random.uniform(0.3, 1.0));
        shareSum += shares.back();
    }
    for (std::size_t s = 0; s + 1 < layout.points; ++s) {
        omega[layout.length(s)] = length * shares[s] / shareSum;
    }
    // Within a class's ranges, anywhere in each; else a walk: a random first heading, then
    // gentle bends and now and then a sharp one (a fold or a hook), each kept in [−π, π].
    double heading = random.uniform(-kPi, kPi);
    for (std::size_t s = 0; s + 1 < layout.points; ++s) {
        const double low = bounds.lower[layout.heading(s)], high = bounds.upper[layout.heading(s)];
        if (high - low <= 2 * kPi + 1e-9) {
            omega[layout.heading(s)] = random.uniform(low, high);
            continue;
        }
        if (s > 0) {
            const double sharp = (random.uniform() < 0.5 ? -1 : 1) * random.uniform(1.2, 2.6);
            heading = std::remainder(
                heading + (random.uniform() < 0.25 ? sharp : 0.5 * random.normal()), 2 * kPi);
        }
        omega[layout.heading(s)] = heading;
    }
    for (std::size_t t = 0; t < layout.points; ++t) {
        const std::size_t j = layout.pressure(t);
        const double high = std::min(2.5, bounds.upper[j]);
        omega[j] = random.uniform(std::min(std::max(0.4, bounds.lower[j]), high), high);
    }
    // Place the walk in the box: shrink it if it is larger, then start it where it fits.
    const std::vector<TrajectoryPoint> walk = pathGenomePoints(omega, 0, points);
    const auto [minX, maxX] = std::minmax_element(
        walk.begin(), walk.end(), [](const auto& a, const auto& b) { return a.x < b.x; });
    const auto [minY, maxY] = std::minmax_element(
        walk.begin(), walk.end(), [](const auto& a, const auto& b) { return a.y < b.y; });
    const double extent = std::max(maxX->x - minX->x, maxY->y - minY->y);
    const double shrink = extent > box ? box / extent : 1.0;
    for (std::size_t s = 0; s + 1 < layout.points; ++s) {
        omega[layout.length(s)] *= shrink;
    }
    const double width = (maxX->x - minX->x) * shrink, height = (maxY->y - minY->y) * shrink;
    omega[layout.startX()] = random.uniform(0, box - width) + (walk[0].x - minX->x) * shrink;
    omega[layout.startY()] = random.uniform(0, box - height) + (walk[0].y - minY->y) * shrink;
    for (std::size_t j = half; j < omega.size(); ++j) {
        omega[j] = bounds.lower[j] + random.uniform() * (bounds.upper[j] - bounds.lower[j]);
    }
    return omega;
}

}  // namespace calligraphy
