// SPDX-License-Identifier: Apache-2.0
// The brushwork measures a written stroke is held against real strokes with: the width profile
// along the stroke against the class's real band, the blob check, and shape fidelity beside the
// round pen's.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "learning/brushwork.h"
#include "learning/stroke_priors.h"
#include "robot/brush.h"
#include "robot/stroke_writer.h"
#include "strokes/dataset_file.h"
#include "strokes/training_sets.h"

using namespace calligraphy;

namespace {

constexpr double kMmPerUnit = 60.0 / 1024;

StrokeTrajectory line(std::vector<std::pair<double, double>> xy, double pressure) {
    StrokeTrajectory t;
    t.order = PointOrder::AsGiven;
    for (const auto& [x, y] : xy) {
        t.points.push_back({x, y, pressure});
    }
    return t;
}

TEST(Brushwork, TheRealWidthBandIsOrderedAndHoldsMostRealStrokes) {
    for (const StrokeClass stroke : {StrokeClass::Heng, StrokeClass::Na, StrokeClass::DuanPie}) {
        const BrushworkReference reference =
            measureBrushworkReference(defaultDataset(), stroke, 60.0);
        ASSERT_TRUE(reference.widthBand.measured);
        for (std::size_t k = 0; k < kWidthStations; ++k) {
            EXPECT_GT(reference.widthBand.low[k], 0) << k;
            EXPECT_LE(reference.widthBand.low[k], reference.widthBand.median[k]) << k;
            EXPECT_LE(reference.widthBand.median[k], reference.widthBand.high[k]) << k;
        }
        // A band of 10-90 % at each station: a real test stroke lies in it at most stations,
        // not all (the band is no envelope).
        EXPECT_GT(reference.realWidthAgreement, 0.6);
        EXPECT_LT(reference.realWidthAgreement, 0.95);
    }
    // 捺 presses into its foot: wider at the end than at the start, as the font draws it.
    const WidthBand na = measureBrushworkReference(defaultDataset(), StrokeClass::Na).widthBand;
    EXPECT_GT(na.median[kWidthStations - 3], 1.3 * na.median[2]);
}

TEST(Brushwork, AConstantPressureLineHasAFlatWidthProfileOfTheBrushsWidth) {
    const WritingSetup setup = defaultWritingSetup();
    const StrokeMotion motion =
        measureStrokeMotion(line({{0.2, 0.5}, {0.5, 0.5}, {0.8, 0.5}}, 1.5), setup);
    const double width = 2 * footprintRadius(setup.brush, 1.5 * setup.mapping.depthPerPressure);
    for (const double w : motion.widthProfileMm) {
        EXPECT_NEAR(w, width, 1e-9);
    }
    WidthBand band;
    band.measured = true;
    band.low.fill(width - 0.1);
    band.high.fill(width + 0.1);
    EXPECT_EQ(widthAgreement(motion.widthProfileMm, band), 1.0);
    band.low.fill(width + 0.05);
    EXPECT_EQ(widthAgreement(motion.widthProfileMm, band), 0.0);
    EXPECT_EQ(widthAgreement(motion.widthProfileMm, WidthBand{}), 1.0);  // nothing to agree with
}

TEST(Brushwork, TheBlobCheckPassesRealStrokesAndCatchesABlob) {
    const StrokeDataset& dataset = defaultDataset();
    for (const StrokeClassInfo& info : strokeClassTable()) {
        const BrushworkReference reference = measureBrushworkReference(dataset, info.stroke);
        int blobs = 0, count = 0;
        for (const StrokeRef& ref : dataset.strokesOf(info.stroke, Split::Test)) {
            const StrokeRecord& record = dataset.stroke(ref);
            const std::vector<Polyline> polygons = flattenOutline(record.outline);
            double peak = 0;
            for (const Point2& m : record.median) {
                peak = std::max(peak, outlineWidthAt(m, polygons) * kMmPerUnit);
            }
            blobs += isInkBlob(peak, polylineLength(record.median) * kMmPerUnit, reference.blob);
            ++count;
        }
        EXPECT_LE(blobs, std::max(1, count / 25)) << info.id << ": " << blobs << " of " << count;
    }
    // A short, heavily pressed 横: a filled ellipse, not a bar.
    const StrokePriors& heng = [] {
        static const StrokePriors priors = measureStrokePriors(defaultDataset(), StrokeClass::Heng);
        return std::cref(priors);
    }();
    const WritingSetup setup = defaultWritingSetup();
    const StrokeMotion blob = measureStrokeMotion(line({{0.45, 0.5}, {0.55, 0.5}}, 4.0), setup);
    EXPECT_TRUE(isInkBlob(blob.peakWidthMm, blob.centreLineMm, heng.brushwork.blob));
    const StrokeMotion bar =
        measureStrokeMotion(line({{0.2, 0.5}, {0.5, 0.52}, {0.75, 0.53}}, 1.0), setup);
    EXPECT_FALSE(isInkBlob(bar.peakWidthMm, bar.centreLineMm, heng.brushwork.blob));
}

TEST(Brushwork, ShapeFidelityIsTheOverlapWithTheNearestRealStroke) {
    const StrokeDataset& dataset = defaultDataset();
    const std::vector<SampleSpec> test = selectClassSamples(dataset, StrokeClass::Heng).test;
    const std::vector<GrayImage> real = renderSamples(dataset, test);
    EXPECT_DOUBLE_EQ(inkOverlap(real[0], real[0]), 1.0);
    EXPECT_DOUBLE_EQ(shapeFidelity(real[3], real), 1.0);  // it is among them
    EXPECT_EQ(shapeFidelity(real[3], {}), 0.0);
    EXPECT_EQ(inkOverlap(GrayImage(28, 28), GrayImage(28, 28)), 0.0);
    // The round pen traces the real medians: close to the real shapes, not identical.
    const BrushworkReference reference = measureBrushworkReference(dataset, StrokeClass::Heng);
    EXPECT_EQ(reference.realShapes.size(), test.size());
    EXPECT_GT(reference.roundPenFidelity, 0.5);
    EXPECT_LT(reference.roundPenFidelity, 0.98);
}

// The class fitness's packed shapes give the report's fidelity to the bit, for real strokes,
// noise and a blank, and nothing for an image of another size.
TEST(Brushwork, PackedShapesGiveTheNearestOverlapToTheBit) {
    const StrokeDataset& dataset = defaultDataset();
    const std::vector<GrayImage> real =
        renderSamples(dataset, selectClassSamples(dataset, StrokeClass::Na).test);
    const ShapeSet shapes(real);
    EXPECT_EQ(shapes.size(), real.size());
    std::vector<GrayImage> probes = {real[2], GrayImage(28, 28, 0.0f)};
    std::uint64_t state = 12345;
    for (int k = 0; k < 20; ++k) {
        GrayImage noise(28, 28, 0.0f);
        for (float& v : noise.pixels) {
            state = state * 6364136223846793005ULL + 1442695040888963407ULL;
            v = static_cast<float>((state >> 40) % 1000) / 1000.0f * (k % 2 ? 1.0f : 0.7f);
        }
        probes.push_back(noise);
    }
    for (const GrayImage& probe : probes) {
        EXPECT_EQ(shapes.nearestOverlap(probe), shapeFidelity(probe, real));
    }
    EXPECT_EQ(shapes.nearestOverlap(real[2]), 1.0);
    EXPECT_EQ(shapes.nearestOverlap(GrayImage(32, 32, 1.0f)), 0.0);
    EXPECT_EQ(ShapeSet().nearestOverlap(real[2]), 0.0);
    EXPECT_THROW(ShapeSet({GrayImage(28, 28), GrayImage(32, 32)}), std::invalid_argument);
}

// Learning climbs the training split's shapes; the report measures the test split's.
TEST(Brushwork, TheFitnessShapesAreTrainingStrokesNotTheReportsTestStrokes) {
    const StrokeDataset& dataset = defaultDataset();
    const BrushworkReference reference = measureBrushworkReference(dataset, StrokeClass::Heng);
    EXPECT_EQ(reference.trainingShapes.size(), kFitnessShapes);
    // The test strokes are not among them (each would overlap itself fully; two different
    // strokes may now and then give the same 28×28 pixels) ...
    int identical = 0;
    for (const GrayImage& test : reference.realShapes) {
        identical += reference.trainingShapes.nearestOverlap(test) == 1.0 ? 1 : 0;
    }
    EXPECT_LT(identical, 10);
    // ... yet real 横 resemble them far more than a 捺 does.
    const std::vector<GrayImage> na =
        renderSamples(dataset, selectClassSamples(dataset, StrokeClass::Na).test);
    double heng = 0, other = 0;
    for (std::size_t k = 0; k < 20; ++k) {
        heng += reference.trainingShapes.nearestOverlap(reference.realShapes[k]) / 20;
        other += reference.trainingShapes.nearestOverlap(na[k]) / 20;
    }
    EXPECT_GT(heng, other + 0.15);
}

}  // namespace
