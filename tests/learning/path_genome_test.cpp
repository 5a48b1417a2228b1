// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <cmath>

#include "learning/path_genome.h"
#include "learning/trajectory_model.h"

using namespace calligraphy;

namespace {

constexpr double kPi = 3.14159265358979323846;

// An L: 0.4 to the right from (0.2, 0.8), then 0.3 straight down; pressures 1, 2, 3.
std::vector<double> lShape(double angleSpread, double lengthSpread) {
    const PathGenomeLayout layout{3};
    std::vector<double> omega(pathGenomeDimension(3), 0.0);
    omega[layout.startX()] = 0.2;
    omega[layout.startY()] = 0.8;
    omega[layout.heading(0)] = 0;
    omega[layout.heading(1)] = -kPi / 2;
    omega[layout.length(0)] = 0.4;
    omega[layout.length(1)] = 0.3;
    for (std::size_t t = 0; t < 3; ++t) {
        omega[layout.pressure(t)] = 1.0 + static_cast<double>(t);
    }
    const std::size_t half = layout.half();
    omega[half + layout.heading(0)] = omega[half + layout.heading(1)] = angleSpread;
    omega[half + layout.length(0)] = omega[half + layout.length(1)] = lengthSpread;
    return omega;
}

}  // namespace

TEST(PathGenome, BuildsThePathFromHeadingsAndLengths) {
    const std::vector<TrajectoryPoint> path = pathGenomePoints(lShape(0, 0), 0, 3);
    ASSERT_EQ(path.size(), 3u);
    EXPECT_NEAR(path[1].x, 0.6, 1e-12);
    EXPECT_NEAR(path[1].y, 0.8, 1e-12);
    EXPECT_NEAR(path[2].x, 0.6, 1e-12);
    EXPECT_NEAR(path[2].y, 0.5, 1e-12);
    EXPECT_DOUBLE_EQ(path[2].pressure, 3.0);
}

TEST(PathGenome, WithoutSpreadEverySampleIsTheMeanPath) {
    const std::vector<double> omega = lShape(0, 0);
    const TrajectoryModel model = decodeTrajectoryModel(omega, TrajectoryEncoding::Path);
    Random random(3);
    const StrokeTrajectory sample = sampleTrajectory(model, PointOrder::AsGiven, random);
    for (std::size_t t = 0; t < 3; ++t) {
        EXPECT_NEAR(sample.points[t].x, model.mean[t].x, 1e-12);
        EXPECT_NEAR(sample.points[t].y, model.mean[t].y, 1e-12);
        EXPECT_NEAR(model.spread[t].x, 0.0, 1e-6);  // an estimate from samples
    }
}

// The learner decodes each candidate only to sample it: the sampling decode must draw exactly
// the samples of the full model (the same stream, the same points), for either encoding.
TEST(PathGenome, TheSamplingDecodeDrawsTheSamplesOfTheFullModel) {
    for (const TrajectoryEncoding encoding :
         {TrajectoryEncoding::Path, TrajectoryEncoding::Points}) {
        const std::vector<double> omega = lShape(kMaxAngleSpread, 0.05);
        const TrajectoryModel full = decodeTrajectoryModel(omega, encoding);
        const TrajectoryModel lean = decodeTrajectoryModelForSampling(omega, encoding);
        Random a(5), b(5);
        for (int n = 0; n < 20; ++n) {
            const StrokeTrajectory x = sampleTrajectory(full, PointOrder::AsGiven, a);
            const StrokeTrajectory y = sampleTrajectory(lean, PointOrder::AsGiven, b);
            ASSERT_EQ(x.points.size(), y.points.size());
            for (std::size_t t = 0; t < x.points.size(); ++t) {
                EXPECT_EQ(x.points[t].x, y.points[t].x);
                EXPECT_EQ(x.points[t].y, y.points[t].y);
                EXPECT_EQ(x.points[t].pressure, y.points[t].pressure);
            }
        }
    }
    EXPECT_THROW(decodeTrajectoryModelForSampling(std::vector<double>(7), TrajectoryEncoding::Path),
                 std::invalid_argument);
}

// What the path coordinates are for: a sample varies as a writer would — a bar a little
// longer, a fold a little steeper — and stays the same stroke, never a zig-zag of jittered
// points. Every sample of the L goes right, then down, in that order.
TEST(PathGenome, SamplesVaryButKeepTheirShapeAndOrder) {
    const TrajectoryModel model =
        decodeTrajectoryModel(lShape(kMaxAngleSpread, 0.05), TrajectoryEncoding::Path);
    Random random(11);
    double barLengthSpread = 0;
    for (int n = 0; n < 200; ++n) {
        const StrokeTrajectory s = sampleTrajectory(model, PointOrder::AsGiven, random);
        const double barX = s.points[1].x - s.points[0].x, barY = s.points[1].y - s.points[0].y;
        const double foldX = s.points[2].x - s.points[1].x, foldY = s.points[2].y - s.points[1].y;
        EXPECT_GT(barX, 0.2) << "sample " << n;  // the bar still runs to the right
        EXPECT_LT(std::abs(barY), 0.2) << "sample " << n;
        EXPECT_LT(foldY, -0.1) << "sample " << n;  // then the fold runs down
        EXPECT_LT(std::abs(foldX), 0.15) << "sample " << n;
        barLengthSpread += std::abs(std::hypot(barX, barY) - 0.4);
    }
    EXPECT_GT(barLengthSpread / 200, 0.02);  // and the samples do differ
    // The spread the envelope shows grows along the path: the end moves with every segment.
    EXPECT_GT(model.spread[2].x, model.spread[1].y);
}

TEST(PathGenome, RandomMembersLieInTheirBoundsAndTheirPathsInTheBox) {
    Random random(21);
    const double box = 0.6;
    const DeBounds bounds = pathGenomeBounds(6, box);
    for (int n = 0; n < 100; ++n) {
        const std::vector<double> omega = randomPathGenome(6, box, 0.3, random);
        ASSERT_EQ(omega.size(), bounds.lower.size());
        for (std::size_t i = 0; i < omega.size(); ++i) {
            EXPECT_GE(omega[i], bounds.lower[i] - 1e-12) << "member " << n << " value " << i;
            EXPECT_LE(omega[i], bounds.upper[i] + 1e-12) << "member " << n << " value " << i;
        }
        for (const TrajectoryPoint& p : pathGenomePoints(omega, 0, 6)) {
            EXPECT_GE(p.x, -1e-9);
            EXPECT_LE(p.x, box + 1e-9);
            EXPECT_GE(p.y, -1e-9);
            EXPECT_LE(p.y, box + 1e-9);
        }
    }
}

TEST(PathGenome, RandomMembersHeadWithinTheirSegmentsRanges) {
    const std::vector<HeadingRange> ranges = {
        {-0.2, 0.2}, {-0.3, 0.1}, {-1.8, -1.3}, {-1.9, -1.2}, {2.8, 3.6}};
    const DeBounds bounds = pathGenomeBounds(6, 0.8, ranges);
    const PathGenomeLayout layout{6};
    Random random(4);
    for (int n = 0; n < 50; ++n) {
        const std::vector<double> omega = randomPathGenome(6, bounds, 0.3, random);
        for (std::size_t s = 0; s < ranges.size(); ++s) {
            EXPECT_GE(omega[layout.heading(s)], ranges[s].low) << "member " << n;
            EXPECT_LE(omega[layout.heading(s)], ranges[s].high) << "member " << n;
        }
    }
}

TEST(PathGenome, TheDimensionIsThePapersSixT) {
    EXPECT_EQ(pathGenomeDimension(6), trajectoryModelDimension(6));
    EXPECT_EQ(trajectoryModelDimension(6, TrajectoryEncoding::Path), 36u);
    EXPECT_THROW(pathGenomeDimension(1), std::invalid_argument);
    EXPECT_EQ(
        encodeTrajectoryModel(decodeTrajectoryModel(lShape(0.1, 0.02), TrajectoryEncoding::Path)),
        lShape(0.1, 0.02));
}
