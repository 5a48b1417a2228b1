// SPDX-License-Identifier: Apache-2.0
#include "export/program_layout.h"

#include <algorithm>

#include "trajectory/smooth_path.h"
#include "trajectory/timed_path.h"

namespace calligraphy {

std::vector<ToolPath> sideBySideToolPaths(const WritingSetup& setup,
                                          const std::vector<StrokeTrajectory>& trajectories,
                                          const std::vector<std::string>& labels, double gapMm) {
    std::vector<ToolPath> paths;
    for (std::size_t k = 0; k < trajectories.size(); ++k) {
        validateTrajectory(trajectories[k]);
        StrokeToBoard mapping = setup.mapping;
        mapping.originX += static_cast<double>(k) * (mapping.gamma + gapMm);
        const TimedPath timed =
            timePath(SmoothPath(orderedPoints(trajectories[k])), mapping, setup.timing);
        ToolPath path;
        path.label = k < labels.size() ? labels[k] : "stroke " + std::to_string(k + 1);
        path.timeStep = timed.timeStep;
        path.board = timed.board;
        paths.push_back(std::move(path));
    }
    return paths;
}

Eigen::Isometry3d programFrame(ProgramDialect dialect, const WritingSetup& setup,
                               const Eigen::Vector3d& offset) {
    if (dialect == ProgramDialect::Grbl) {
        return Eigen::Isometry3d::Identity();
    }
    return Eigen::Translation3d(offset) * setup.board.robotFromBoard;
}

WorkArea defaultWorkArea(const WritingSetup& setup, const Eigen::Isometry3d& programFromBoard) {
    const double low = -(setup.mapping.depthPerPressure * kMaxPressure + 1);
    const double high = setup.timing.hoverHeight + 10;
    WorkArea area;
    area.min = Eigen::Vector3d::Constant(1e300);
    area.max = Eigen::Vector3d::Constant(-1e300);
    for (double x : {0.0, setup.board.width}) {
        for (double y : {0.0, setup.board.height}) {
            for (double z : {low, high}) {
                const Eigen::Vector3d p = programFromBoard * Eigen::Vector3d(x, y, z);
                area.min = area.min.cwiseMin(p);
                area.max = area.max.cwiseMax(p);
            }
        }
    }
    return area;
}

}  // namespace calligraphy
