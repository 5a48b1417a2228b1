// SPDX-License-Identifier: Apache-2.0
#include "trajectory/board_mapping.h"

namespace calligraphy {

Eigen::Vector3d boardPoint(const StrokeToBoard& mapping, const TrajectoryPoint& point) {
    return {mapping.originX + mapping.gamma * point.x, mapping.originY + mapping.gamma * point.y,
            -mapping.depthPerPressure * point.pressure};
}

}  // namespace calligraphy
