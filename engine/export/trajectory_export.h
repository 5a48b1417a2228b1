// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "robot/arm_model.h"
#include "robot/writing_setup.h"
#include "strokes/stroke_class.h"
#include "trajectory/stroke_trajectory.h"

namespace calligraphy {

/// Where a step of the dense motion is (WritingMotion's phases).
enum class MotionPhase { Approach, Write, Lift };
const char* motionPhaseName(MotionPhase phase);  ///< "approach" / "write" / "lift"
/// InputError for an unknown name.
MotionPhase motionPhaseFromName(const std::string& name);

/// One trajectory point, in writing order (orderedPoints), in every frame: the stroke frame
/// (x, y ∈ [0, 1], y up; pressure ∈ [0, 5]), the board frame (mm, Eq. 15; z = −depth), the robot
/// frame (mm; see ArmModel) and the arm's joints reaching it (rad, closed-form IK).
struct ExportedPoint {
    int sample = 0;  ///< which trajectory (0 for the mean)
    int index = 0;   ///< position in writing order: 0 is where the brush comes down
    TrajectoryPoint stroke;
    Eigen::Vector3d board = Eigen::Vector3d::Zero();
    Eigen::Vector3d robot = Eigen::Vector3d::Zero();
    JointVector joints = JointVector::Zero();
};

/// One time step of the planned motion (planWritingMotion: settle and descent, the stroke, the
/// lift), at the set-up's time step.
struct ExportedStep {
    int sample = 0;
    int step = 0;
    double time = 0;  ///< s from the start of this sample's motion
    MotionPhase phase = MotionPhase::Approach;
    Eigen::Vector3d board = Eigen::Vector3d::Zero();
    Eigen::Vector3d robot = Eigen::Vector3d::Zero();
    JointVector joints = JointVector::Zero();
};

/// What `export trajectory` writes: the points and the dense motion of one or more trajectories
/// of one class.
struct TrajectoryExport {
    StrokeClass stroke = StrokeClass::Heng;
    std::string source;  ///< free text: which run, mean or which samples and seed
    double timeStep = 0.001;
    std::vector<ExportedPoint> points;
    std::vector<ExportedStep> steps;
};

/// Plans every trajectory with the set-up (InputError naming the bad point or the unreachable
/// position) and collects both tables.
TrajectoryExport buildTrajectoryExport(const WritingSetup& setup, StrokeClass stroke,
                                       const std::vector<StrokeTrajectory>& trajectories,
                                       const std::string& source);

/// CSV (layout in docs/exports.md): `#` comment lines (format, class, source, frames), a
/// header, then one `point` row per point and one `step` row per time step; numbers as the
/// shortest text that reads back exactly, a field that does not apply left empty.
std::string trajectoryExportCsv(const TrajectoryExport& exported);
/// Reads trajectoryExportCsv's output back (exactly); InputError naming `where` and the line.
TrajectoryExport parseTrajectoryExportCsv(const std::string& text, const std::string& where);

/// JSON: {"format": "calligraphy-trajectory-export", "version": 1, "class", "source",
/// "time_step_s", "frames": {…}, "samples": [{"sample", "points": [{"index", "stroke": [x, y,
/// pressure], "board_mm": [x, y, z], "robot_mm": [x, y, z], "joints_rad": [θ1…θ4]}], "steps":
/// [{"t_s", "phase", "board_mm", "robot_mm", "joints_rad"}]}]}.
std::string trajectoryExportJson(const TrajectoryExport& exported);

/// `export joints`: one row per time step, `sample,step,t_s,phase,theta1_deg…theta4_deg,
/// tip_x_mm,tip_y_mm,tip_z_mm` (degrees; the tip in the robot frame).
std::string jointAnglesCsv(const TrajectoryExport& exported);

}  // namespace calligraphy
