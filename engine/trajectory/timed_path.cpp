// SPDX-License-Identifier: Apache-2.0
#include "trajectory/timed_path.h"

#include <algorithm>
#include <cmath>

#include "core/errors.h"

namespace calligraphy {

double minimumJerk(double tau) {
    tau = std::clamp(tau, 0.0, 1.0);
    return tau * tau * tau * (10 + tau * (-15 + 6 * tau));
}

namespace {

std::size_t stepsFor(double seconds, double timeStep) {
    return static_cast<std::size_t>(std::max(1.0, std::ceil(seconds / timeStep)));
}

}  // namespace

TimedPath timePath(const SmoothPath& path, const StrokeToBoard& mapping, const Timing& timing) {
    if (!(timing.timeStep > 0) || !(timing.peakSpeed > 0) || !(timing.approachTime > 0) ||
        !(timing.liftTime > 0) || timing.settleTime < 0 || timing.hoverHeight < 0) {
        throw InputError("timing: time step, peak speed and phase times must be positive");
    }
    TimedPath timed;
    timed.timeStep = timing.timeStep;
    const Eigen::Vector3d first = boardPoint(mapping, path.at(0));
    const Eigen::Vector3d last = boardPoint(mapping, path.at(path.length()));
    const Eigen::Vector3d firstHover(first.x(), first.y(), timing.hoverHeight);
    const Eigen::Vector3d lastHover(last.x(), last.y(), timing.hoverHeight);

    const std::size_t settle =
        timing.settleTime > 0 ? stepsFor(timing.settleTime, timing.timeStep) : 0;
    // A vertical move of distance D in time T peaks at 1.875·D/T: never faster than the stroke.
    const auto moveTime = [&](double minimum, double distance) {
        return std::max(minimum, 1.875 * distance / timing.peakSpeed);
    };
    const std::size_t approach =
        stepsFor(moveTime(timing.approachTime, (firstHover - first).norm()), timing.timeStep);
    const double lengthMm = path.length() * mapping.gamma;
    const std::size_t write =
        stepsFor(std::max(0.1, 1.875 * lengthMm / timing.peakSpeed), timing.timeStep);
    const std::size_t lift =
        stepsFor(moveTime(timing.liftTime, (lastHover - last).norm()), timing.timeStep);
    timed.board.reserve(settle + approach + write + lift + 1);

    for (std::size_t i = 0; i < settle; ++i) {
        timed.board.push_back(firstHover);
    }
    for (std::size_t i = 0; i < approach; ++i) {
        const double s = minimumJerk(static_cast<double>(i) / approach);
        timed.board.push_back(firstHover + s * (first - firstHover));
    }
    timed.writeBegin = timed.board.size();
    for (std::size_t i = 0; i <= write; ++i) {
        const double s = minimumJerk(static_cast<double>(i) / write) * path.length();
        timed.board.push_back(boardPoint(mapping, path.at(s)));
    }
    timed.writeEnd = timed.board.size();
    for (std::size_t i = 1; i <= lift; ++i) {
        const double s = minimumJerk(static_cast<double>(i) / lift);
        timed.board.push_back(last + s * (lastHover - last));
    }
    return timed;
}

}  // namespace calligraphy
