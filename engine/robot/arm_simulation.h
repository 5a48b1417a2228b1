// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "robot/arm_model.h"
#include "robot/writing_setup.h"

namespace calligraphy {

/// How far the simulated brush tip was from where it was told to be (mm).
struct TrackingError {
    double rms = 0;
    double max = 0;
    std::size_t samples = 0;
};

/// The simulated arm's physical parameters (our choice: a small hobby arm with a brush).
/// The simulation runs in SI units internally (m, kg, s); the interface is in mm.
struct SimulationParameters {
    double timeStep = 0.001;  ///< s, fixed: 1 kHz control and integration
    /// Link masses (kg): column, upper arm, forearm, end link with the brush and holder.
    std::array<double, 4> linkMass{0.5, 0.35, 0.3, 0.15};
    /// The motors' torque limits (N·m); the passive joint's is its linkage's strength.
    std::array<double, 4> maxTorque{3, 8, 5, 3};
    /// Bullet's implicit PD joint motors (btMultiBodyJointMotor): each step the solver asks for
    /// the joint velocity  v = v_d + kp·(q_d − q)/Δt  (kd = 1), within the torque limit, so
    /// kp is the fraction of a position error corrected per step.
    double positionGain = 0.1;
    double velocityGain = 1.0;
    /// The hairs' compliance: pressed δ mm into the paper they push the tip up with
    /// hairStiffness·δ N and drag it back against its motion with hairFriction times that.
    double hairStiffness = 0.2;  ///< N/mm
    double hairFriction = 0.3;
};

/// What happened, one entry per commanded sample.
struct SimulationRecord {
    std::vector<Eigen::Vector3d> tip;  ///< the simulated tip (relaxed-hair tip), robot frame, mm
    std::vector<double> depth;         ///< mm below the board's surface (≤ 0: not touching)
    std::vector<JointVector> joints;   ///< measured joint angles, rad
    TrackingError tracking;            ///< tip vs command over all samples
};

/// Simulates the arm of `setup` in Bullet (btMultiBody: four links with masses and inertias,
/// revolute joints, motors driven towards the inverse kinematics of each commanded tip position;
/// the passive joint held at −(θ2 + θ3) of the measured angles by its linkage, modelled as a
/// stiff motor) with the board as a static collider, found under the tip by a ray test each
/// step to give the brush's depth. The arm starts at rest on the first command. A fresh
/// dynamics world per call: deterministic and safe to call from several threads at once.
/// Throws InputError naming the first unreachable command.
SimulationRecord simulateArm(const WritingSetup& setup,
                             const std::vector<Eigen::Vector3d>& commandedTip,
                             const SimulationParameters& parameters = {});

}  // namespace calligraphy
