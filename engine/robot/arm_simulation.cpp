// SPDX-License-Identifier: Apache-2.0
#include "robot/arm_simulation.h"

#include <cmath>
#include <memory>

#include <BulletCollision/CollisionDispatch/btCollisionWorld.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointMotor.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletCollisionCommon.h>

#include "core/errors.h"

namespace calligraphy {

namespace {

constexpr double kMetresPerMm = 1e-3;
constexpr int kLinks = 4;
// The ray that finds the board under the tip reaches this far above and below it.
constexpr double kRayReachMm = 50;
// The arm's link colliders' broadphase group (they collide with nothing).
constexpr int kLinkCollisionGroup = 1 << 6;

btVector3 toBullet(const Eigen::Vector3d& mm) {
    return btVector3(static_cast<btScalar>(mm.x() * kMetresPerMm),
                     static_cast<btScalar>(mm.y() * kMetresPerMm),
                     static_cast<btScalar>(mm.z() * kMetresPerMm));
}

Eigen::Vector3d toMm(const btVector3& metres) {
    return Eigen::Vector3d(metres.x(), metres.y(), metres.z()) / kMetresPerMm;
}

btVector3 btv(double x, double y, double z) {
    return btVector3(static_cast<btScalar>(x), static_cast<btScalar>(y), static_cast<btScalar>(z));
}

// Slender-rod inertia (kg·m²) of a link of mass m and length L (m) along `axis` (0 x, 2 z),
// with a 1 cm radius about the rod's own axis.
btVector3 rodInertia(double mass, double length, int axis) {
    const double transverse = mass * length * length / 12 + mass * 1e-4 / 4;
    const double axial = mass * 1e-4 / 2;
    return axis == 0 ? btv(axial, transverse, transverse) : btv(transverse, transverse, axial);
}

// One Bullet world holding the arm and the board; members are destroyed in reverse order.
struct World {
    btDefaultCollisionConfiguration configuration;
    btCollisionDispatcher dispatcher{&configuration};
    btDbvtBroadphase broadphase;
    btMultiBodyConstraintSolver solver;
    btMultiBodyDynamicsWorld world{&dispatcher, &broadphase, &solver, &configuration};
    btBoxShape boardShape{btVector3(1, 1, 1)};
    btCollisionObject board;
    std::unique_ptr<btMultiBody> arm;
    std::vector<std::unique_ptr<btMultiBodyJointMotor>> motors;
    std::vector<std::unique_ptr<btCollisionShape>> linkShapes;
    std::vector<std::unique_ptr<btMultiBodyLinkCollider>> linkColliders;
    btVector3 tipInLink4{0, 0, 0};  // relative to link 4's centre of mass, m

    World(const WritingSetup& setup, const SimulationParameters& parameters,
          const JointVector& start)
        : boardShape(btv(setup.board.width / 2 * kMetresPerMm,
                         setup.board.height / 2 * kMetresPerMm,
                         setup.board.thickness / 2 * kMetresPerMm)) {
        world.setGravity(btVector3(0, 0, btScalar(-9.81)));
        // The board: a static box whose top face is the paper (board z = 0).
        const Eigen::Isometry3d robotFromBoardCentre =
            setup.board.robotFromBoard * Eigen::Translation3d(setup.board.width / 2,
                                                              setup.board.height / 2,
                                                              -setup.board.thickness / 2);
        const Eigen::Quaterniond rotation(robotFromBoardCentre.linear());
        btTransform boardPose;
        boardPose.setOrigin(toBullet(robotFromBoardCentre.translation()));
        boardPose.setRotation(
            btQuaternion(static_cast<btScalar>(rotation.x()), static_cast<btScalar>(rotation.y()),
                         static_cast<btScalar>(rotation.z()), static_cast<btScalar>(rotation.w())));
        board.setCollisionShape(&boardShape);
        board.setWorldTransform(boardPose);
        world.addCollisionObject(&board);

        buildArm(setup.arm, parameters, start);
    }

    ~World() {
        for (auto& motor : motors) {
            world.removeMultiBodyConstraint(motor.get());
        }
        for (auto& collider : linkColliders) {
            world.removeCollisionObject(collider.get());
        }
        world.removeMultiBody(arm.get());
        world.removeCollisionObject(&board);
    }

    World(const World&) = delete;
    World& operator=(const World&) = delete;

    // All link frames are parallel to the robot frame at q = 0 (the arm stretched out along x),
    // so Bullet's joint angles are the DH angles: θ1 about z, θ2…θ4 about −y (positive lifts).
    void buildArm(const ArmModel& model, const SimulationParameters& parameters,
                  const JointVector& start) {
        const double d = model.d * kMetresPerMm, a1 = model.a1 * kMetresPerMm,
                     a2 = model.a2 * kMetresPerMm, a3 = model.a3 * kMetresPerMm,
                     brush = model.brushLength * kMetresPerMm;
        const auto& m = parameters.linkMass;
        arm = std::make_unique<btMultiBody>(kLinks, btScalar(1), btVector3(1, 1, 1), true, false);
        arm->setBaseWorldTransform(btTransform::getIdentity());
        const btQuaternion same = btQuaternion::getIdentity();
        const btVector3 vertical(0, 0, 1), lift(0, -1, 0);
        arm->setupRevolute(0, static_cast<btScalar>(m[0]), rodInertia(m[0], d, 2), -1, same,
                           vertical, btv(0, 0, 0), btv(0, 0, d / 2), true);
        arm->setupRevolute(1, static_cast<btScalar>(m[1]), rodInertia(m[1], a1, 0), 0, same, lift,
                           btv(0, 0, d / 2), btv(a1 / 2, 0, 0), true);
        arm->setupRevolute(2, static_cast<btScalar>(m[2]), rodInertia(m[2], a2, 0), 1, same, lift,
                           btv(a1 / 2, 0, 0), btv(a2 / 2, 0, 0), true);
        // The end link: a3 level, the holder and brush hanging from its end; its centre of mass
        // sits out along a3 and down the brush.
        const btVector3 endCom = btv(0.6 * a3, 0, -0.3 * brush);
        const btVector3 endInertia = btv(
            m[3] * brush * brush / 12, m[3] * (a3 * a3 + brush * brush) / 12, m[3] * a3 * a3 / 12);
        arm->setupRevolute(3, static_cast<btScalar>(m[3]), endInertia, 2, same, lift,
                           btv(a2 / 2, 0, 0), endCom, true);
        tipInLink4 = btv(a3, 0, -brush) - endCom;
        arm->finalizeMultiDof();
        arm->setLinearDamping(0);
        arm->setAngularDamping(0);
        arm->setUseGyroTerm(true);
        world.addMultiBody(arm.get());
        for (int i = 0; i < kLinks; ++i) {
            arm->setJointPos(i, static_cast<btScalar>(start[i]));
            arm->setJointVel(i, 0);
        }
        // Each link gets a collider: Bullet assigns a multibody's constraints (the motors) to the
        // simulation island of its link colliders and skips those of a body without any. They
        // collide with nothing (filter mask 0): the rigid links never reach the board, and the
        // brush's contact is the compliant hair model below. Rays ignore them too.
        const btScalar radius = btScalar(0.015);
        linkShapes.push_back(std::make_unique<btCapsuleShapeZ>(radius, static_cast<btScalar>(d)));
        linkShapes.push_back(std::make_unique<btCapsuleShapeX>(radius, static_cast<btScalar>(a1)));
        linkShapes.push_back(std::make_unique<btCapsuleShapeX>(radius, static_cast<btScalar>(a2)));
        linkShapes.push_back(std::make_unique<btBoxShape>(btv(a3 / 2, radius, brush / 2)));
        btAlignedObjectArray<btQuaternion> scratchRotations;
        btAlignedObjectArray<btVector3> scratchOrigins;
        for (int i = 0; i < kLinks; ++i) {
            auto collider = std::make_unique<btMultiBodyLinkCollider>(arm.get(), i);
            collider->setCollisionShape(linkShapes[static_cast<std::size_t>(i)].get());
            world.addCollisionObject(collider.get(), kLinkCollisionGroup, 0);
            arm->getLink(i).m_collider = collider.get();
            linkColliders.push_back(std::move(collider));
        }
        arm->updateCollisionObjectWorldTransforms(scratchRotations, scratchOrigins);
        for (int i = 0; i < kLinks; ++i) {
            const double impulse =
                parameters.maxTorque[static_cast<std::size_t>(i)] * parameters.timeStep;
            motors.push_back(std::make_unique<btMultiBodyJointMotor>(
                arm.get(), i, btScalar(0), static_cast<btScalar>(impulse)));
            world.addMultiBodyConstraint(motors.back().get());
        }
    }

    btVector3 tipWorld() const { return arm->localPosToWorld(kLinks - 1, tipInLink4); }

    // Depth (mm) of the tip below the board surface right under it; negative above it.
    double depthBelowBoard(const btVector3& tip) {
        const btScalar reach = static_cast<btScalar>(kRayReachMm * kMetresPerMm);
        const btVector3 from = tip + btVector3(0, 0, reach), to = tip - btVector3(0, 0, reach);
        btCollisionWorld::ClosestRayResultCallback hit(from, to);
        world.rayTest(from, to, hit);
        if (!hit.hasHit()) {
            return -kRayReachMm;
        }
        return (hit.m_hitPointWorld.z() - tip.z()) / kMetresPerMm;
    }
};

}  // namespace

SimulationRecord simulateArm(const WritingSetup& setup,
                             const std::vector<Eigen::Vector3d>& commandedTip,
                             const SimulationParameters& parameters) {
    SimulationRecord record;
    if (commandedTip.empty()) {
        return record;
    }
    if (!(parameters.timeStep > 0)) {
        throw InputError("simulation: the time step must be positive");
    }
    std::vector<JointVector> target;
    target.reserve(commandedTip.size());
    for (const Eigen::Vector3d& tip : commandedTip) {
        target.push_back(inverseKinematics(setup.arm, tip));
    }
    World world(setup, parameters, target.front());
    btMultiBody& arm = *world.arm;
    const double dt = parameters.timeStep;
    const std::size_t n = commandedTip.size();
    record.tip.reserve(n);
    record.depth.reserve(n);
    record.joints.reserve(n);
    double squared = 0;

    auto measure = [&](std::size_t i) {
        const btVector3 tip = world.tipWorld();
        const double depth = world.depthBelowBoard(tip);
        JointVector q;
        for (int j = 0; j < kLinks; ++j) {
            q[j] = arm.getJointPos(j);
        }
        record.tip.push_back(toMm(tip));
        record.depth.push_back(depth);
        record.joints.push_back(q);
        const double error = (record.tip.back() - commandedTip[i]).norm();
        squared += error * error;
        record.tracking.max = std::max(record.tracking.max, error);
        return std::make_pair(tip, depth);
    };

    auto [tip, depth] = measure(0);
    btVector3 previousTip = tip;
    for (std::size_t i = 1; i < n; ++i) {
        // Drive each joint towards the command for the end of this step.
        for (int j = 0; j < kLinks; ++j) {
            double goal = target[i][j];
            double speed = (target[i][j] - target[i - 1][j]) / dt;
            if (j == kLinks - 1) {
                // The passive joint follows the linkage: −(θ2 + θ3) of the measured arm.
                goal = -(arm.getJointPos(1) + arm.getJointPos(2));
                speed = -(arm.getJointVel(1) + arm.getJointVel(2));
            }
            auto& motor = *world.motors[static_cast<std::size_t>(j)];
            motor.setPositionTarget(static_cast<btScalar>(goal),
                                    static_cast<btScalar>(parameters.positionGain));
            motor.setVelocityTarget(static_cast<btScalar>(speed),
                                    static_cast<btScalar>(parameters.velocityGain));
        }
        // The hairs push back when pressed into the paper, and drag against the motion.
        if (depth > 0) {
            const double push = parameters.hairStiffness * depth;  // N
            btVector3 force = btv(0, 0, push);
            btVector3 velocity = (tip - previousTip) / static_cast<btScalar>(dt);
            velocity.setZ(0);
            if (velocity.length() > btScalar(1e-6)) {
                force -=
                    velocity.normalized() * static_cast<btScalar>(parameters.hairFriction * push);
            }
            const btVector3 com = arm.localPosToWorld(kLinks - 1, btVector3(0, 0, 0));
            arm.addLinkForce(kLinks - 1, force);
            arm.addLinkTorque(kLinks - 1, (tip - com).cross(force));
        }
        // maxSubSteps = 0: exactly one step of dt, no accumulator rounding.
        world.world.stepSimulation(static_cast<btScalar>(dt), 0);
        previousTip = tip;
        std::tie(tip, depth) = measure(i);
    }
    record.tracking.samples = n;
    record.tracking.rms = std::sqrt(squared / static_cast<double>(n));
    return record;
}

}  // namespace calligraphy
