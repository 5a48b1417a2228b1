// SPDX-License-Identifier: Apache-2.0
#pragma once

#include "core/gray_image.h"

namespace calligraphy {

/// A point on the canvas, in pixels (x right, y down the rows).
struct PixelPoint {
    float x, y;
};

/// One footprint of the brush on the canvas, in pixels: the round belly about the tip and the
/// tail that trails behind it (see BrushModel).
struct BrushStamp {
    PixelPoint centre;
    float radius;
    PixelPoint tailTip;
    float tailRadius;
};

/// The uneven capsule: the union of the discs whose radius varies linearly from ra at a to rb
/// at b. Signed distance by Quílez's closed form, with everything that does not depend on the
/// pixel computed once per capsule (the stamping loop evaluates millions of pixels).
class UnevenCapsule {
  public:
    UnevenCapsule(PixelPoint a, PixelPoint b, float ra, float rb);

    /// False only where the capsule is surely more than half a pixel away (no coverage): the
    /// disc about the segment's middle that holds it, grown by the anti-aliasing half pixel.
    /// Three multiply-adds instead of a square root and the branches of distance().
    bool mayCover(float px, float py) const {
        const float dx = px - middleX, dy = py - middleY;
        return dx * dx + dy * dy <= reachSquared;
    }

    float distance(float px, float py) const;

    // The terms, public for the vector kernel (which must compute exactly what distance() does).
    PixelPoint a;
    PixelPoint ab{0, 0};
    float ra, rb;
    float h = 0, inverseH = 0, cx = 0, cy = 0;
    float middleX = 0, middleY = 0, reachSquared = 0;
    bool nested = false;  ///< one disc holds the other: the bigger disc (a, ra) is the shape
};

/// How drawStamp's pixels are computed. Every kernel writes the same canvas to the bit (same
/// operations in the same order, no fused multiply-adds; tested): the choice is speed only.
enum class StampKernel {
    Portable,  ///< one pixel at a time, any CPU
    Avx512,    ///< 16 pixels of a row at once (AVX-512F)
};

/// Whether this CPU runs `kernel`.
bool stampKernelAvailable(StampKernel kernel);

/// The fastest kernel this CPU runs (asked once).
StampKernel fastestStampKernel();

/// Rasterises the belly swept from `from` to `to` (or `to`'s belly alone when `from` is null)
/// and the tail of `to` into the canvas: coverage from the signed distance with one pixel of
/// anti-aliasing ramp, combined by maximum. `kernel` must be available.
void drawStamp(GrayImage& canvas, const BrushStamp* from, const BrushStamp& to,
               StampKernel kernel = fastestStampKernel());

}  // namespace calligraphy
