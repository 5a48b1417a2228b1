// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "core/random.h"
#include "robot/stamp_raster.h"

using namespace calligraphy;

namespace {

// Footprints of every kind the stamping loop makes: tiny and large bellies, tails along and
// against the motion, one disc inside the other (a press in place), partly or wholly off the
// canvas; the canvas already holds ink (some of it full), as it does mid-stroke.
BrushStamp randomStamp(Random& random, int size) {
    const float radius = static_cast<float>(random.uniform(0.2, 14));
    const PixelPoint centre{static_cast<float>(random.uniform(-10, size + 10)),
                            static_cast<float>(random.uniform(-10, size + 10))};
    const double heading = random.uniform(0, 6.2831853);
    const float tail = static_cast<float>(random.uniform(0, 2)) * radius;
    return {centre, radius,
            PixelPoint{centre.x - tail * static_cast<float>(std::cos(heading)),
                       centre.y + tail * static_cast<float>(std::sin(heading))},
            static_cast<float>(random.uniform(0, 1)) * radius};
}

GrayImage inkedCanvas(Random& random, int size) {
    GrayImage canvas(size, size, 0.0f);
    for (float& pixel : canvas.pixels) {
        const double draw = random.uniform();
        pixel = draw < 0.5 ? 0.0f : draw < 0.7 ? 1.0f : static_cast<float>(random.uniform());
    }
    return canvas;
}

bool sameBits(const GrayImage& a, const GrayImage& b) {
    return a.pixels.size() == b.pixels.size() &&
           std::memcmp(a.pixels.data(), b.pixels.data(), sizeof(float) * a.pixels.size()) == 0;
}

}  // namespace

TEST(StampRaster, PortableKernelIsAlwaysThere) {
    EXPECT_TRUE(stampKernelAvailable(StampKernel::Portable));
    EXPECT_TRUE(stampKernelAvailable(fastestStampKernel()));
}

TEST(StampRaster, TheVectorKernelWritesThePortableKernelsCanvasToTheBit) {
    if (!stampKernelAvailable(StampKernel::Avx512)) {
        GTEST_SKIP() << "this CPU has no AVX-512F";
    }
    Random random(20261218);
    int inked = 0;
    for (int trial = 0; trial < 3000; ++trial) {
        const int size = trial % 3 == 0 ? 56 : 17 + trial % 40;  // rows not a multiple of 16
        const GrayImage start = inkedCanvas(random, size);
        const BrushStamp previous = randomStamp(random, size);
        BrushStamp next = randomStamp(random, size);
        if (trial % 4 == 1) {  // a press in place: the one disc holds the other
            next.centre = {previous.centre.x + 0.1f, previous.centre.y};
            next.radius = previous.radius + 0.5f;
        }
        if (trial % 4 == 2) {  // the usual step: a pixel or two along
            next.centre = {previous.centre.x + 1.5f, previous.centre.y - 0.75f};
        }
        const BrushStamp* from = trial % 5 == 0 ? nullptr : &previous;
        GrayImage portable = start, vector = start;
        drawStamp(portable, from, next, StampKernel::Portable);
        drawStamp(vector, from, next, StampKernel::Avx512);
        ASSERT_TRUE(sameBits(portable, vector)) << "trial " << trial;
        inked += !sameBits(portable, start);
    }
    EXPECT_GT(inked, 1500);  // most stamps reach the canvas: the comparison saw ink
}

TEST(StampRaster, CoverageRampsOverOnePixelAtTheBellysEdge) {
    GrayImage canvas(40, 40, 0.0f);
    const BrushStamp dot{{20, 20}, 8, {20, 20}, 0};
    drawStamp(canvas, nullptr, dot, fastestStampKernel());
    EXPECT_FLOAT_EQ(canvas.at(20, 20), 1.0f);  // inside
    EXPECT_FLOAT_EQ(canvas.at(20, 33), 0.0f);  // 13.5 px from the centre
    // Pixel (27, 19)'s centre (27.5, 19.5) lies 7.517 px from the centre: 0.48 px inside.
    EXPECT_NEAR(canvas.at(27, 19), 0.983, 0.002);
    // Drawn again, nothing changes (ink over ink stays ink).
    GrayImage again = canvas;
    drawStamp(again, nullptr, dot, fastestStampKernel());
    EXPECT_TRUE(sameBits(canvas, again));
}
