// SPDX-License-Identifier: Apache-2.0
// The trajectory and joint-angle exports: the CSV reads back exactly, the frames agree with
// Eq. 15 and the robot placement, the stroke's order and direction are kept, bad files are
// refused with the line named.

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "core/errors.h"
#include "export/gallery_samples.h"
#include "export/learned_run_fixture.h"
#include "export/run_exports.h"
#include "export/trajectory_export.h"
#include "learning/learned_model.h"
#include "support/test_files.h"

using namespace calligraphy;
using calligraphy::testing::contains;
using calligraphy::testing::errorMessage;

namespace {

TrajectoryExport sampleExport(int samples) {
    const auto run = calligraphy::testing::freshFolder("trajectory-export");
    calligraphy::testing::writeTestRun(run);
    const LearnedModel learned = readLearnedModel(run, StrokeClass::Na);
    const std::vector<StrokeTrajectory> trajectories =
        samples == 0 ? std::vector<StrokeTrajectory>{meanTrajectory(learned)}
                     : galleryTrajectories(learned, samples);
    return buildTrajectoryExport(defaultWritingSetup(), StrokeClass::Na, trajectories, "test");
}

bool same(double a, double b) {
    return (std::isnan(a) && std::isnan(b)) || a == b;
}

}  // namespace

TEST(TrajectoryExport, PointsKeepWritingOrderAndAgreeAcrossFrames) {
    const TrajectoryExport exported = sampleExport(0);
    const WritingSetup setup = defaultWritingSetup();
    ASSERT_EQ(exported.points.size(), 6u);
    // na is written from top left (x 0.2, y 0.9) down to the right: index 0 first.
    EXPECT_EQ(exported.points.front().index, 0);
    EXPECT_DOUBLE_EQ(exported.points.front().stroke.x, 0.2);
    EXPECT_DOUBLE_EQ(exported.points.back().stroke.x, 0.95);
    for (const ExportedPoint& p : exported.points) {
        // Eq. 15 with the default mapping (x_s = y_s = 30 mm, γ = 60 mm, κ = 1).
        EXPECT_NEAR(p.board.x(), 30 + 60 * p.stroke.x, 1e-9);
        EXPECT_NEAR(p.board.y(), 30 + 60 * p.stroke.y, 1e-9);
        EXPECT_NEAR(p.board.z(), -p.stroke.pressure, 1e-9);
        EXPECT_TRUE(p.robot.isApprox(robotPoint(setup, p.board), 1e-12));
        EXPECT_LT((tipPosition(setup.arm, p.joints) - p.robot).norm(), 1e-6);
    }
    // The dense motion starts hovering above the first point and writes through the last.
    const ExportedStep& first = exported.steps.front();
    EXPECT_EQ(first.phase, MotionPhase::Approach);
    EXPECT_NEAR(first.board.x(), exported.points.front().board.x(), 1e-9);
    EXPECT_GT(first.board.z(), 0);
    EXPECT_EQ(exported.steps.back().phase, MotionPhase::Lift);
    const auto write =
        std::find_if(exported.steps.begin(), exported.steps.end(),
                     [](const ExportedStep& s) { return s.phase == MotionPhase::Write; });
    ASSERT_NE(write, exported.steps.end());
    EXPECT_LT((write->board - exported.points.front().board).norm(), 1e-6);
    EXPECT_NEAR(exported.steps[1].time - exported.steps[0].time, 0.001, 1e-12);
}

TEST(TrajectoryExport, CsvRoundTripsExactly) {
    const TrajectoryExport exported = sampleExport(3);
    const std::string csv = trajectoryExportCsv(exported);
    const TrajectoryExport back = parseTrajectoryExportCsv(csv, "test.csv");
    EXPECT_EQ(back.stroke, exported.stroke);
    EXPECT_EQ(back.source, exported.source);
    EXPECT_EQ(back.timeStep, exported.timeStep);
    ASSERT_EQ(back.points.size(), exported.points.size());
    ASSERT_EQ(back.steps.size(), exported.steps.size());
    for (std::size_t i = 0; i < back.points.size(); ++i) {
        const ExportedPoint &a = exported.points[i], &b = back.points[i];
        EXPECT_EQ(a.sample, b.sample);
        EXPECT_EQ(a.index, b.index);
        EXPECT_TRUE(same(a.stroke.x, b.stroke.x) && same(a.stroke.y, b.stroke.y) &&
                    same(a.stroke.pressure, b.stroke.pressure));
        EXPECT_EQ(a.board, b.board);
        EXPECT_EQ(a.robot, b.robot);
        EXPECT_EQ(a.joints, b.joints);
    }
    for (std::size_t i = 0; i < back.steps.size(); ++i) {
        const ExportedStep &a = exported.steps[i], &b = back.steps[i];
        ASSERT_EQ(a.sample, b.sample);
        ASSERT_EQ(a.step, b.step);
        ASSERT_EQ(a.time, b.time);
        ASSERT_EQ(a.phase, b.phase);
        ASSERT_EQ(a.board, b.board);
        ASSERT_EQ(a.joints, b.joints);
    }
    EXPECT_EQ(trajectoryExportCsv(back), csv);
}

TEST(TrajectoryExport, BadCsvIsRefusedWithTheLineNamed) {
    const std::string csv = trajectoryExportCsv(sampleExport(0));
    EXPECT_TRUE(
        contains(errorMessage<InputError>([] { parseTrajectoryExportCsv("a,b\n", "x.csv"); }),
                 "not a trajectory export"));
    std::string damaged = csv;
    const std::size_t at = damaged.find("point,0,2,");
    damaged.replace(at, 10, "point,0,z,");
    const std::string message =
        errorMessage<InputError>([&] { parseTrajectoryExportCsv(damaged, "x.csv"); });
    EXPECT_TRUE(contains(message, "x.csv line 10")) << message;
    EXPECT_TRUE(contains(message, "'z' is not a number")) << message;
    std::string truncated = csv.substr(0, csv.rfind(','));
    EXPECT_TRUE(contains(
        errorMessage<InputError>([&] { parseTrajectoryExportCsv(truncated, "x"); }), "fields"));
}

TEST(TrajectoryExport, JsonAndJointAnglesDescribeTheSameMotion) {
    const TrajectoryExport exported = sampleExport(2);
    const nlohmann::json json = nlohmann::json::parse(trajectoryExportJson(exported));
    EXPECT_EQ(json["format"], "calligraphy-trajectory-export");
    EXPECT_EQ(json["class"], "na");
    ASSERT_EQ(json["samples"].size(), 2u);
    EXPECT_EQ(json["samples"][1]["points"].size(), 6u);
    EXPECT_DOUBLE_EQ(json["samples"][0]["points"][0]["stroke"][0].get<double>(),
                     exported.points[0].stroke.x);

    const std::string joints = jointAnglesCsv(exported);
    std::istringstream lines(joints);
    std::string line;
    int rows = 0;
    std::string firstRow;
    while (std::getline(lines, line)) {
        if (!line.empty() && line[0] != '#' && line.rfind("sample,", 0) != 0) {
            if (rows++ == 0) {
                firstRow = line;
            }
        }
    }
    EXPECT_EQ(static_cast<std::size_t>(rows), exported.steps.size());
    // theta1 in degrees in the fifth field.
    std::vector<std::string> fields;
    std::istringstream row(firstRow);
    for (std::string f; std::getline(row, f, ',');) {
        fields.push_back(f);
    }
    ASSERT_EQ(fields.size(), 11u);
    EXPECT_NEAR(std::stod(fields[4]), exported.steps[0].joints[0] * 180 / M_PI, 1e-3);
    EXPECT_NEAR(std::stod(fields[10]), exported.steps[0].robot.z(), 1e-3);
}

TEST(TrajectoryExport, RunExportDrawsTheGallerysSamplesByDefault) {
    const auto run = calligraphy::testing::freshFolder("run-trajectory-export");
    calligraphy::testing::writeTestRun(run);
    TrajectoryChoice choice;
    choice.samples = 2;
    const TrajectoryExport exported = exportRunTrajectories(run, StrokeClass::Heng, choice);
    const std::vector<StrokeTrajectory> gallery =
        galleryTrajectories(readLearnedModel(run, StrokeClass::Heng), 2);
    ASSERT_EQ(exported.points.size(), 12u);
    EXPECT_EQ(exported.points[6].sample, 1);
    EXPECT_EQ(exported.points[6].stroke.x, orderedPoints(gallery[1]).front().x);
    EXPECT_TRUE(contains(exported.source, "seed 7"));  // the run's seed

    TrajectoryChoice seedOnly;
    seedOnly.seed = 3;
    EXPECT_TRUE(contains(
        errorMessage<InputError>([&] { exportRunTrajectories(run, StrokeClass::Heng, seedOnly); }),
        "--seed needs --samples"));
    // A thinner real brush presses deeper for the same widths.
    const RealBrush thin{brushFromProfile({1.2, 0.6}), "thin.json"};
    const TrajectoryExport deeper = exportRunTrajectories(run, StrokeClass::Heng, {}, thin);
    const TrajectoryExport plain = exportRunTrajectories(run, StrokeClass::Heng, {});
    EXPECT_LT(deeper.points[1].board.z(), plain.points[1].board.z());
    EXPECT_EQ(deeper.points[1].board.x(), plain.points[1].board.x());
}
