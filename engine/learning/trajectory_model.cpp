// SPDX-License-Identifier: Apache-2.0
#include "learning/trajectory_model.h"

#include "core/errors.h"
#include "learning/path_genome.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace calligraphy {

namespace {

void checkModelVectorSize(const std::vector<double>& omega, TrajectoryEncoding encoding) {
    if (omega.size() % 6 != 0 || omega.size() < 12) {
        throw std::invalid_argument(std::string("A ") +
                                    (encoding == TrajectoryEncoding::Path ? "path " : "") +
                                    "trajectory model vector has 6T values, T ≥ 2 (got " +
                                    std::to_string(omega.size()) + ")");
    }
}

}  // namespace

const char* trajectoryEncodingName(TrajectoryEncoding encoding) {
    return encoding == TrajectoryEncoding::Path ? "path" : "points";
}

TrajectoryEncoding trajectoryEncodingFromName(const std::string& name) {
    if (name == "points") {
        return TrajectoryEncoding::Points;
    }
    if (name == "path") {
        return TrajectoryEncoding::Path;
    }
    throw InputError("unknown trajectory encoding '" + name + "' (expected points or path)");
}

std::size_t trajectoryModelDimension(int points, TrajectoryEncoding encoding) {
    if (encoding == TrajectoryEncoding::Path) {
        return pathGenomeDimension(points);
    }
    if (points < 2) {
        throw std::invalid_argument("A trajectory model needs T ≥ 2 points (got " +
                                    std::to_string(points) + ")");
    }
    return 6u * static_cast<std::size_t>(points);
}

DeBounds trajectoryModelBounds(int points, double box, TrajectoryEncoding encoding) {
    if (encoding == TrajectoryEncoding::Path) {
        return pathGenomeBounds(points, box);
    }
    if (!(box > 0 && box <= 1)) {
        throw std::invalid_argument("the trajectory box must be in (0, 1] (got " +
                                    std::to_string(box) + ")");
    }
    const std::size_t d = trajectoryModelDimension(points);
    DeBounds bounds{std::vector<double>(d, 0.0), std::vector<double>(d, 0.0)};
    const std::size_t half = d / 2;
    for (std::size_t t = 0; t < half / 3; ++t) {
        bounds.upper[3 * t + 0] = box;
        bounds.upper[3 * t + 1] = box;
        bounds.upper[3 * t + 2] = kMaxPressure;
        bounds.upper[half + 3 * t + 0] = kMaxCoordinateSpread * box;
        bounds.upper[half + 3 * t + 1] = kMaxCoordinateSpread * box;
        bounds.upper[half + 3 * t + 2] = kMaxPressureSpread;
    }
    return bounds;
}

TrajectoryModel decodeTrajectoryModel(const std::vector<double>& omega,
                                      TrajectoryEncoding encoding) {
    if (encoding == TrajectoryEncoding::Path) {
        checkModelVectorSize(omega, encoding);
        TrajectoryModel model;
        model.encoding = encoding;
        model.genome = omega;
        model.mean = pathGenomePoints(omega, 0, static_cast<int>(omega.size() / 6));
        for (TrajectoryPoint& p : model.mean) {
            p = {std::clamp(p.x, 0.0, 1.0), std::clamp(p.y, 0.0, 1.0),
                 std::clamp(p.pressure, 0.0, kMaxPressure)};
        }
        model.spread = pathGenomePointSpread(omega);
        return model;
    }
    checkModelVectorSize(omega, encoding);
    const std::size_t points = omega.size() / 6;
    const std::size_t half = omega.size() / 2;
    TrajectoryModel model;
    for (std::size_t t = 0; t < points; ++t) {
        model.mean.push_back({omega[3 * t], omega[3 * t + 1], omega[3 * t + 2]});
        model.spread.push_back(
            {omega[half + 3 * t], omega[half + 3 * t + 1], omega[half + 3 * t + 2]});
    }
    return model;
}

TrajectoryModel decodeTrajectoryModelForSampling(const std::vector<double>& omega,
                                                 TrajectoryEncoding encoding) {
    if (encoding != TrajectoryEncoding::Path) {
        return decodeTrajectoryModel(omega, encoding);  // its samples are drawn from mean ± spread
    }
    checkModelVectorSize(omega, encoding);
    TrajectoryModel model;
    model.encoding = encoding;
    model.genome = omega;
    return model;
}

std::vector<double> encodeTrajectoryModel(const TrajectoryModel& model) {
    if (model.encoding == TrajectoryEncoding::Path) {
        return model.genome;
    }
    std::vector<double> omega;
    for (const TrajectoryPoint& p : model.mean) {
        omega.insert(omega.end(), {p.x, p.y, p.pressure});
    }
    for (const TrajectoryPoint& s : model.spread) {
        omega.insert(omega.end(), {s.x, s.y, s.pressure});
    }
    return omega;
}

StrokeTrajectory sampleTrajectory(const TrajectoryModel& model, PointOrder order, Random& random) {
    if (model.encoding == TrajectoryEncoding::Path) {
        return samplePathGenome(model.genome, order, random);
    }
    StrokeTrajectory trajectory;
    trajectory.order = order;
    for (std::size_t t = 0; t < model.mean.size(); ++t) {
        const TrajectoryPoint& m = model.mean[t];
        const TrajectoryPoint& s = model.spread[t];
        TrajectoryPoint p;
        p.x = std::clamp(m.x + s.x * random.normal(), 0.0, 1.0);
        p.y = std::clamp(m.y + s.y * random.normal(), 0.0, 1.0);
        p.pressure = std::clamp(m.pressure + s.pressure * random.normal(), 0.0, kMaxPressure);
        trajectory.points.push_back(p);
    }
    return trajectory;
}

}  // namespace calligraphy
