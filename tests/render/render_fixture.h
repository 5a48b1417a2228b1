// SPDX-License-Identifier: Apache-2.0
#pragma once

// The scene the render tests and the benchmark draw: a 横折钩 (horizontal, fold and hook) —
// the stroke of the paper's Fig. 9 — written with the default set-up.

#include "render/writing_render.h"
#include "trajectory/stroke_trajectory.h"

namespace calligraphy::testing {

inline StrokeTrajectory hengzhegouTrajectory() {
    StrokeTrajectory trajectory;
    trajectory.order = PointOrder::AsGiven;
    trajectory.points = {{0.08, 0.80, 1.6}, {0.45, 0.83, 1.3}, {0.80, 0.86, 2.2},
                         {0.76, 0.50, 2.0}, {0.73, 0.14, 1.9}, {0.58, 0.22, 0.4}};
    return trajectory;
}

/// The model.json `learn` would write for that stroke (format of trajectoryModelJson).
inline std::string hengzhegouModelJson() {
    return R"({"format": "calligraphy-trajectory-model", "version": 1, "class": "hengzhegou",
  "order": "as-given", "writer": "kinematic", "points": 6,
  "mean": [[0.08, 0.80, 1.6], [0.45, 0.83, 1.3], [0.80, 0.86, 2.2], [0.76, 0.50, 2.0],
           [0.73, 0.14, 1.9], [0.58, 0.22, 0.4]],
  "spread": [[0.01, 0.01, 0.1], [0.01, 0.01, 0.1], [0.01, 0.01, 0.1], [0.01, 0.01, 0.1],
             [0.01, 0.01, 0.1], [0.01, 0.01, 0.1]],
  "fitness": 0.9, "found_at_generation": 10, "generations": 20, "population": 10,
  "samples": 4, "F": 0.9, "Cr": 0.6, "seed": 1}
)";
}

}  // namespace calligraphy::testing
