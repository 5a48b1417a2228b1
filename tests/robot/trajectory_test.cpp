// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/errors.h"
#include "trajectory/board_mapping.h"
#include "trajectory/smooth_path.h"
#include "trajectory/stroke_trajectory.h"
#include "trajectory/timed_path.h"
#include "trajectory/trajectory_json.h"

using namespace calligraphy;

namespace {

StrokeTrajectory sixPoints() {
    return {{{0.1, 0.5, 2},
             {0.3, 0.55, 2.5},
             {0.5, 0.5, 1},
             {0.6, 0.4, 3},
             {0.8, 0.45, 2},
             {0.9, 0.5, 0.5}},
            PointOrder::AsGiven};
}

std::string errorOf(const StrokeTrajectory& trajectory) {
    try {
        validateTrajectory(trajectory);
    } catch (const InputError& error) {
        return error.what();
    }
    return "";
}

}  // namespace

TEST(Trajectory, BadInputGivesAnErrorNamingThePointAndTheReason) {
    EXPECT_EQ(errorOf(sixPoints()), "");
    StrokeTrajectory one{{{0.5, 0.5, 1}}};
    EXPECT_NE(errorOf(one).find("at least 2"), std::string::npos) << errorOf(one);
    EXPECT_NE(errorOf({}).find("0 point"), std::string::npos);

    StrokeTrajectory nan = sixPoints();
    nan.points[2].pressure = std::numeric_limits<double>::quiet_NaN();
    EXPECT_NE(errorOf(nan).find("point 3"), std::string::npos) << errorOf(nan);
    EXPECT_NE(errorOf(nan).find("finite"), std::string::npos);

    StrokeTrajectory outside = sixPoints();
    outside.points[1].x = 1.2;
    EXPECT_NE(errorOf(outside).find("point 2"), std::string::npos);
    EXPECT_NE(errorOf(outside).find("[0, 1]"), std::string::npos);

    StrokeTrajectory pressed = sixPoints();
    pressed.points[5].pressure = 5.5;
    EXPECT_NE(errorOf(pressed).find("pressure outside [0, 5]"), std::string::npos);

    StrokeTrajectory empty{{{0.4, 0.4, 1}, {0.4, 0.4, 3}, {0.4, 0.4, 2}}};
    EXPECT_NE(errorOf(empty).find("empty path"), std::string::npos) << errorOf(empty);
}

TEST(Trajectory, SortedOrderIsThePapersXThenY) {
    StrokeTrajectory trajectory{{{0.5, 0.2, 1}, {0.1, 0.9, 2}, {0.5, 0.1, 3}, {0.3, 0.3, 4}},
                                PointOrder::SortedXY};
    const auto sorted = orderedPoints(trajectory);
    EXPECT_EQ(sorted[0].pressure, 2);
    EXPECT_EQ(sorted[1].pressure, 4);
    EXPECT_EQ(sorted[2].pressure, 3);  // equal x: smaller y first
    EXPECT_EQ(sorted[3].pressure, 1);
    trajectory.order = PointOrder::AsGiven;
    EXPECT_EQ(orderedPoints(trajectory)[0].pressure, 1);
}

TEST(Trajectory, JsonRoundTripAndClearErrors) {
    const StrokeTrajectory original = sixPoints();
    const StrokeTrajectory back = parseTrajectoryJson(trajectoryToJson(original, "heng"));
    ASSERT_EQ(back.points.size(), original.points.size());
    EXPECT_EQ(back.order, PointOrder::AsGiven);
    for (std::size_t i = 0; i < back.points.size(); ++i) {
        EXPECT_EQ(back.points[i].x, original.points[i].x);
        EXPECT_EQ(back.points[i].pressure, original.points[i].pressure);
    }
    const auto message = [](const std::string& text) {
        try {
            parseTrajectoryJson(text, "t.json");
        } catch (const InputError& error) {
            return std::string(error.what());
        }
        return std::string();
    };
    EXPECT_NE(message("{").find("not valid JSON"), std::string::npos);
    EXPECT_NE(message(R"({"format":"x"})").find("not a trajectory file"), std::string::npos);
    const std::string head = R"({"format":"calligraphy-trajectory","version":1,)";
    EXPECT_NE(message(head + R"("points":[[0,0,1],[0.5,null,1]]})").find("point 2"),
              std::string::npos);
    EXPECT_NE(message(head + R"("points":[[0,0,1]]})").find("at least 2"), std::string::npos);
    EXPECT_NE(message(head + R"("order":"zigzag","points":[[0,0,1],[1,1,1]]})")
                  .find("unknown point order"),
              std::string::npos);
    EXPECT_NE(
        message(R"({"format":"calligraphy-trajectory","version":7,"points":[]})").find("version"),
        std::string::npos);
    EXPECT_THROW(readTrajectoryFile("/nonexistent/t.json"), InputError);
}

TEST(SmoothPath, PassesThroughEveryPointAndStaysSmooth) {
    const auto points = orderedPoints(sixPoints());
    const SmoothPath path(points);
    // Every sample point is on the tabulated curve (the table holds each segment's start).
    for (const TrajectoryPoint& point : points) {
        bool found = false;
        for (const TrajectoryPoint& sample : path.table()) {
            found |= std::hypot(sample.x - point.x, sample.y - point.y) < 1e-12 &&
                     std::abs(sample.pressure - point.pressure) < 1e-12;
        }
        EXPECT_TRUE(found) << point.x << ", " << point.y;
    }
    EXPECT_NEAR(path.at(0).x, 0.1, 1e-12);
    EXPECT_NEAR(path.at(path.length()).x, 0.9, 1e-12);
    // No corners: the tangent turns by little between neighbouring arc lengths.
    double previousX = 0, previousY = 0;
    path.tangentAt(0, previousX, previousY);
    for (int i = 1; i <= 400; ++i) {
        double dx = 0, dy = 0;
        path.tangentAt(path.length() * i / 400, dx, dy);
        EXPECT_GT(dx * previousX + dy * previousY, 0.9) << i;
        previousX = dx;
        previousY = dy;
    }
    // Two points: a straight line, pressure interpolated between them.
    const SmoothPath line({{0, 0.5, 1}, {1, 0.5, 3}});
    EXPECT_NEAR(line.length(), 1, 1e-12);
    EXPECT_NEAR(line.at(0.5).y, 0.5, 1e-12);
    EXPECT_NEAR(line.at(0.5).pressure, 2, 1e-9);
}

TEST(Eq15, MapsTheStrokeBoxOntoTheBoardWithPressureAsDepth) {
    const StrokeToBoard mapping{30, 20, 60, 1};
    const Eigen::Vector3d corner = boardPoint(mapping, {0, 0, 0});
    EXPECT_EQ(corner, Eigen::Vector3d(30, 20, 0));
    const Eigen::Vector3d far = boardPoint(mapping, {1, 0.5, 5});
    EXPECT_EQ(far, Eigen::Vector3d(90, 50, -5));
}

TEST(TimedPath, HoversDescendsWritesAndLiftsSmoothly) {
    const SmoothPath path(orderedPoints(sixPoints()));
    const StrokeToBoard mapping;
    const Timing timing;
    const TimedPath timed = timePath(path, mapping, timing);
    ASSERT_GT(timed.board.size(), 100u);
    EXPECT_NEAR(timed.board.front().z(), timing.hoverHeight, 1e-12);
    EXPECT_NEAR(timed.board.back().z(), timing.hoverHeight, 1e-12);
    EXPECT_TRUE(timed.board[timed.writeBegin].isApprox(boardPoint(mapping, path.at(0))));
    EXPECT_TRUE(
        timed.board[timed.writeEnd - 1].isApprox(boardPoint(mapping, path.at(path.length()))));
    // Minimum jerk: no step moves faster than the peak speed (plus a sampling margin).
    for (std::size_t i = 1; i < timed.board.size(); ++i) {
        const double speed = (timed.board[i] - timed.board[i - 1]).norm() / timed.timeStep;
        EXPECT_LT(speed, timing.peakSpeed * 1.05) << i;
    }
    EXPECT_DOUBLE_EQ(minimumJerk(0), 0);
    EXPECT_DOUBLE_EQ(minimumJerk(1), 1);
    EXPECT_DOUBLE_EQ(minimumJerk(0.5), 0.5);
    Timing bad;
    bad.peakSpeed = 0;
    EXPECT_THROW(timePath(path, mapping, bad), InputError);
}
