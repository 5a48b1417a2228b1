// SPDX-License-Identifier: Apache-2.0
#include "export/trajectory_export.h"

#include <cmath>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/csv_number.h"
#include "core/errors.h"
#include "robot/writing_motion.h"
#include "trajectory/board_mapping.h"

namespace calligraphy {

namespace {

nlohmann::json triple(const Eigen::Vector3d& v) {
    return nlohmann::json::array({v.x(), v.y(), v.z()});
}

nlohmann::json joints(const JointVector& q) {
    return nlohmann::json::array({q[0], q[1], q[2], q[3]});
}

}  // namespace

const char* motionPhaseName(MotionPhase phase) {
    switch (phase) {
        case MotionPhase::Approach:
            return "approach";
        case MotionPhase::Write:
            return "write";
        case MotionPhase::Lift:
            return "lift";
    }
    return "?";
}

MotionPhase motionPhaseFromName(const std::string& name) {
    for (MotionPhase phase : {MotionPhase::Approach, MotionPhase::Write, MotionPhase::Lift}) {
        if (name == motionPhaseName(phase)) {
            return phase;
        }
    }
    throw InputError("unknown motion phase '" + name + "' (approach, write or lift)");
}

TrajectoryExport buildTrajectoryExport(const WritingSetup& setup, StrokeClass stroke,
                                       const std::vector<StrokeTrajectory>& trajectories,
                                       const std::string& source) {
    TrajectoryExport exported;
    exported.stroke = stroke;
    exported.source = source;
    exported.timeStep = setup.timing.timeStep;
    for (std::size_t s = 0; s < trajectories.size(); ++s) {
        const int sample = static_cast<int>(s);
        const std::vector<TrajectoryPoint> ordered = orderedPoints(trajectories[s]);
        const WritingMotion motion = planWritingMotion(setup, trajectories[s]);
        for (std::size_t i = 0; i < ordered.size(); ++i) {
            ExportedPoint point;
            point.sample = sample;
            point.index = static_cast<int>(i);
            point.stroke = ordered[i];
            point.board = boardPoint(setup.mapping, ordered[i]);
            point.robot = robotPoint(setup, point.board);
            point.joints = inverseKinematics(setup.arm, point.robot);
            exported.points.push_back(point);
        }
        for (std::size_t k = 0; k < motion.steps(); ++k) {
            ExportedStep step;
            step.sample = sample;
            step.step = static_cast<int>(k);
            step.time = motion.timeStep * static_cast<double>(k);
            step.phase = k < motion.writeBegin ? MotionPhase::Approach
                         : k < motion.writeEnd ? MotionPhase::Write
                                               : MotionPhase::Lift;
            step.board = motion.boardTip[k];
            step.robot = motion.robotTip[k];
            step.joints = motion.joints[k];
            exported.steps.push_back(step);
        }
    }
    return exported;
}

std::string trajectoryExportJson(const TrajectoryExport& exported) {
    using nlohmann::json;
    json samples = json::array();
    auto sampleObject = [&](int sample) -> json& {
        while (static_cast<int>(samples.size()) <= sample) {
            samples.push_back({{"sample", static_cast<int>(samples.size())},
                               {"points", json::array()},
                               {"steps", json::array()}});
        }
        return samples[static_cast<std::size_t>(sample)];
    };
    for (const ExportedPoint& p : exported.points) {
        sampleObject(p.sample)["points"].push_back(
            {{"index", p.index},
             {"stroke", json::array({p.stroke.x, p.stroke.y, p.stroke.pressure})},
             {"board_mm", triple(p.board)},
             {"robot_mm", triple(p.robot)},
             {"joints_rad", joints(p.joints)}});
    }
    for (const ExportedStep& s : exported.steps) {
        sampleObject(s.sample)["steps"].push_back({{"t_s", s.time},
                                                   {"phase", motionPhaseName(s.phase)},
                                                   {"board_mm", triple(s.board)},
                                                   {"robot_mm", triple(s.robot)},
                                                   {"joints_rad", joints(s.joints)}});
    }
    const json document = {
        {"format", "calligraphy-trajectory-export"},
        {"version", 1},
        {"class", std::string(strokeClassInfo(exported.stroke).id)},
        {"source", exported.source},
        {"time_step_s", exported.timeStep},
        {"frames",
         {{"stroke", "x right, y up the page, both in [0, 1] (the stroke box); pressure in [0, 5]"},
          {"board_mm",
           "origin at the board's lower-left corner as the writer sees it, x right, y up the "
           "page (away from the robot), z out of the paper: z = -depth while the brush presses"},
          {"robot_mm",
           "origin on the arm's base axis at the paper's height, x forward (towards the board), "
           "y to the robot's left, z up"},
          {"joints_rad", "theta1..theta4 of the 4-axis arm (Table 2), radians"}}},
        {"samples", samples},
    };
    return document.dump(1) + "\n";
}

std::string jointAnglesCsv(const TrajectoryExport& exported) {
    std::ostringstream out;
    out << "# calligraphy joint angles v1: class " << strokeClassInfo(exported.stroke).id << "; "
        << exported.source << "\n"
        << "# one row per " << exported.timeStep
        << " s time step; theta in degrees (theta4 = -(theta2 + theta3), the passive wrist); tip "
           "in the robot frame (mm: x forward, y left, z up, origin on the base axis at the "
           "paper's height)\n"
        << "sample,step,t_s,phase,theta1_deg,theta2_deg,theta3_deg,theta4_deg,tip_x_mm,tip_y_mm,"
           "tip_z_mm\n";
    constexpr double kDegrees = 180.0 / 3.14159265358979323846;
    for (const ExportedStep& s : exported.steps) {
        out << s.sample << ',' << s.step << ',' << formatCsvNumber(s.time) << ','
            << motionPhaseName(s.phase);
        for (int j = 0; j < 4; ++j) {
            out << ',' << formatFixed(s.joints[j] * kDegrees, 4);
        }
        for (int j = 0; j < 3; ++j) {
            out << ',' << formatFixed(s.robot[j], 4);
        }
        out << '\n';
    }
    return out.str();
}

}  // namespace calligraphy
