// SPDX-License-Identifier: Apache-2.0
#include "robot/stamp_raster.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#define CALLIGRAPHY_STAMP_AVX512 1
#define CALLIGRAPHY_AVX512_TARGET __attribute__((target("avx512f")))
#endif

// This file is compiled with -ffp-contract=off (engine/robot/CMakeLists.txt): a fused
// multiply-add rounds once where the portable kernel rounds twice, and the kernels must agree
// to the bit.

namespace calligraphy {

UnevenCapsule::UnevenCapsule(PixelPoint from, PixelPoint to, float fromRadius, float toRadius)
    : a(from), ra(fromRadius), rb(toRadius) {
    ab = {to.x - from.x, to.y - from.y};
    h = ab.x * ab.x + ab.y * ab.y;
    middleX = 0.5f * (from.x + to.x);
    middleY = 0.5f * (from.y + to.y);
    const float reach = 0.5f * std::sqrt(h) + std::max(fromRadius, toRadius) + 0.5f;
    reachSquared = reach * reach * 1.0001f + 1e-4f;  // rounding of the test's own terms
    const float dr = fromRadius - toRadius;
    nested = h <= dr * dr;
    if (nested) {
        if (toRadius > fromRadius) {
            a = to;
            ra = toRadius;
        }
        return;
    }
    inverseH = 1 / h;
    cx = std::sqrt(h - dr * dr);
    cy = dr;
}

float UnevenCapsule::distance(float px, float py) const {
    px -= a.x;
    py -= a.y;
    if (nested) {
        return std::sqrt(px * px + py * py) - ra;
    }
    const float qx = std::abs(px * ab.y - py * ab.x) * inverseH;
    const float qy = (px * ab.x + py * ab.y) * inverseH;
    const float k = cx * qy - cy * qx;
    if (k < 0) {
        return std::sqrt(h * (qx * qx + qy * qy)) - ra;
    }
    if (k > cx) {
        return std::sqrt(h * (qx * qx + qy * qy + 1 - 2 * qy)) - rb;
    }
    return cx * qx + cy * qy - ra;
}

namespace {

// The pixels a stamp can touch: its footprints' boxes, one pixel of ramp each side, clipped.
struct PixelBox {
    int x0, x1, y0, y1;
    bool empty() const { return x0 > x1 || y0 > y1; }
};

PixelBox stampBox(const GrayImage& canvas, const BrushStamp* from, const BrushStamp& to) {
    float minX = std::min(to.centre.x - to.radius, to.tailTip.x - to.tailRadius);
    float maxX = std::max(to.centre.x + to.radius, to.tailTip.x + to.tailRadius);
    float minY = std::min(to.centre.y - to.radius, to.tailTip.y - to.tailRadius);
    float maxY = std::max(to.centre.y + to.radius, to.tailTip.y + to.tailRadius);
    if (from != nullptr) {
        minX = std::min(minX, from->centre.x - from->radius);
        maxX = std::max(maxX, from->centre.x + from->radius);
        minY = std::min(minY, from->centre.y - from->radius);
        maxY = std::max(maxY, from->centre.y + from->radius);
    }
    return {std::max(0, static_cast<int>(std::floor(minX - 1))),
            std::min(canvas.width - 1, static_cast<int>(std::ceil(maxX + 1))),
            std::max(0, static_cast<int>(std::floor(minY - 1))),
            std::min(canvas.height - 1, static_cast<int>(std::ceil(maxY + 1)))};
}

void drawPortable(GrayImage& canvas, const PixelBox& box, const UnevenCapsule& sweep,
                  const UnevenCapsule& tail, bool hasTail) {
    for (int y = box.y0; y <= box.y1; ++y) {
        float* row = canvas.pixels.data() + static_cast<std::size_t>(y) * canvas.width;
        const float py = y + 0.5f;
        for (int x = box.x0; x <= box.x1; ++x) {
            if (row[x] >= 1.0f) {
                continue;  // already full ink: nothing to add (most of a dense stroke's inside)
            }
            const float px = x + 0.5f;
            const bool nearSweep = sweep.mayCover(px, py);
            const bool nearTail = hasTail && tail.mayCover(px, py);
            if (!nearSweep && !nearTail) {
                continue;
            }
            float distance = nearSweep ? sweep.distance(px, py) : 1.0f;
            if (distance > -0.5f && nearTail) {
                distance = std::min(distance, tail.distance(px, py));
            }
            const float coverage = std::clamp(0.5f - distance, 0.0f, 1.0f);
            row[x] = std::max(row[x], coverage);
        }
    }
}

#ifdef CALLIGRAPHY_STAMP_AVX512

// _mm512_sqrt_ps and _mm512_cvtepi32_ps through their zero-masked forms: the plain ones pass
// _mm512_undefined_ps(), which GCC 12 reports as maybe-uninitialised (its bug 105593).
CALLIGRAPHY_AVX512_TARGET inline __m512 sqrtLanes(__m512 x) {
    return _mm512_maskz_sqrt_ps(0xFFFF, x);
}

CALLIGRAPHY_AVX512_TARGET inline __m512 floatLanes(__m512i x) {
    return _mm512_maskz_cvtepi32_ps(0xFFFF, x);
}

// UnevenCapsule::mayCover and ::distance for 16 pixels, operation for operation.
struct CapsuleLanes {
    __m512 ax, ay, abx, aby, ra, rb, h, inverseH, cx, cy, middleX, middleY, reachSquared;
    bool nested;

    CALLIGRAPHY_AVX512_TARGET explicit CapsuleLanes(const UnevenCapsule& c)
        : ax(_mm512_set1_ps(c.a.x)),
          ay(_mm512_set1_ps(c.a.y)),
          abx(_mm512_set1_ps(c.ab.x)),
          aby(_mm512_set1_ps(c.ab.y)),
          ra(_mm512_set1_ps(c.ra)),
          rb(_mm512_set1_ps(c.rb)),
          h(_mm512_set1_ps(c.h)),
          inverseH(_mm512_set1_ps(c.inverseH)),
          cx(_mm512_set1_ps(c.cx)),
          cy(_mm512_set1_ps(c.cy)),
          middleX(_mm512_set1_ps(c.middleX)),
          middleY(_mm512_set1_ps(c.middleY)),
          reachSquared(_mm512_set1_ps(c.reachSquared)),
          nested(c.nested) {}

    CALLIGRAPHY_AVX512_TARGET __mmask16 mayCover(__m512 px, __m512 py) const {
        const __m512 dx = _mm512_sub_ps(px, middleX), dy = _mm512_sub_ps(py, middleY);
        const __m512 d2 = _mm512_add_ps(_mm512_mul_ps(dx, dx), _mm512_mul_ps(dy, dy));
        return _mm512_cmp_ps_mask(d2, reachSquared, _CMP_LE_OQ);
    }

    CALLIGRAPHY_AVX512_TARGET __m512 distance(__m512 px, __m512 py) const {
        px = _mm512_sub_ps(px, ax);
        py = _mm512_sub_ps(py, ay);
        if (nested) {
            const __m512 d2 = _mm512_add_ps(_mm512_mul_ps(px, px), _mm512_mul_ps(py, py));
            return _mm512_sub_ps(sqrtLanes(d2), ra);
        }
        const __m512 qx = _mm512_mul_ps(
            _mm512_abs_ps(_mm512_sub_ps(_mm512_mul_ps(px, aby), _mm512_mul_ps(py, abx))), inverseH);
        const __m512 qy =
            _mm512_mul_ps(_mm512_add_ps(_mm512_mul_ps(px, abx), _mm512_mul_ps(py, aby)), inverseH);
        const __m512 k = _mm512_sub_ps(_mm512_mul_ps(cx, qy), _mm512_mul_ps(cy, qx));
        const __mmask16 before = _mm512_cmp_ps_mask(k, _mm512_setzero_ps(), _CMP_LT_OQ);
        const __mmask16 beyond =
            static_cast<__mmask16>(_mm512_cmp_ps_mask(k, cx, _CMP_GT_OQ) & ~before);
        const __m512 alongSquared = _mm512_add_ps(_mm512_mul_ps(qx, qx), _mm512_mul_ps(qy, qy));
        // Beyond b: qx² + qy² + 1 − 2·qy, summed left to right as the portable kernel does.
        const __m512 pastSquared = _mm512_sub_ps(_mm512_add_ps(alongSquared, _mm512_set1_ps(1.0f)),
                                                 _mm512_mul_ps(_mm512_set1_ps(2.0f), qy));
        const __m512 endSquared = _mm512_mask_mov_ps(alongSquared, beyond, pastSquared);
        const __m512 endRadius = _mm512_mask_mov_ps(ra, beyond, rb);
        const __m512 atEnd = _mm512_sub_ps(sqrtLanes(_mm512_mul_ps(h, endSquared)), endRadius);
        const __m512 side =
            _mm512_sub_ps(_mm512_add_ps(_mm512_mul_ps(cx, qx), _mm512_mul_ps(cy, qy)), ra);
        return _mm512_mask_mov_ps(side, static_cast<__mmask16>(before | beyond), atEnd);
    }
};

CALLIGRAPHY_AVX512_TARGET void drawAvx512(GrayImage& canvas, const PixelBox& box,
                                          const UnevenCapsule& sweepCapsule,
                                          const UnevenCapsule& tailCapsule, bool hasTail) {
    const CapsuleLanes sweep(sweepCapsule), tail(tailCapsule);
    const __m512 half = _mm512_set1_ps(0.5f), one = _mm512_set1_ps(1.0f);
    const __m512 zero = _mm512_setzero_ps();
    const __m512i lane = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
    for (int y = box.y0; y <= box.y1; ++y) {
        float* row = canvas.pixels.data() + static_cast<std::size_t>(y) * canvas.width;
        const __m512 py = _mm512_set1_ps(y + 0.5f);
        for (int x = box.x0; x <= box.x1; x += 16) {
            const int count = std::min(16, box.x1 - x + 1);
            const __mmask16 inBox = static_cast<__mmask16>((1u << count) - 1u);
            const __m512 ink = _mm512_maskz_loadu_ps(inBox, row + x);
            const __mmask16 open = _mm512_mask_cmp_ps_mask(inBox, ink, one, _CMP_NGE_UQ);
            const __m512 px =
                _mm512_add_ps(floatLanes(_mm512_add_epi32(_mm512_set1_epi32(x), lane)), half);
            const __mmask16 nearSweep = open & sweep.mayCover(px, py);
            const __mmask16 nearTail = hasTail ? open & tail.mayCover(px, py) : 0;
            const __mmask16 touched = nearSweep | nearTail;
            if (touched == 0) {
                continue;
            }
            __m512 distance = _mm512_mask_mov_ps(one, nearSweep, sweep.distance(px, py));
            const __mmask16 askTail = static_cast<__mmask16>(
                nearTail & _mm512_cmp_ps_mask(distance, _mm512_set1_ps(-0.5f), _CMP_GT_OQ));
            if (askTail != 0) {
                // std::min(distance, t): t only where t < distance.
                const __m512 t = tail.distance(px, py);
                distance = _mm512_mask_mov_ps(
                    distance, askTail & _mm512_cmp_ps_mask(t, distance, _CMP_LT_OQ), t);
            }
            // std::clamp(0.5 − d, 0, 1), then std::max(ink, coverage), as comparisons.
            __m512 coverage = _mm512_sub_ps(half, distance);
            coverage =
                _mm512_mask_mov_ps(coverage, _mm512_cmp_ps_mask(coverage, zero, _CMP_LT_OQ), zero);
            coverage =
                _mm512_mask_mov_ps(coverage, _mm512_cmp_ps_mask(one, coverage, _CMP_LT_OQ), one);
            const __m512 result =
                _mm512_mask_mov_ps(ink, _mm512_cmp_ps_mask(ink, coverage, _CMP_LT_OQ), coverage);
            _mm512_mask_storeu_ps(row + x, touched, result);
        }
    }
}

#endif

}  // namespace

bool stampKernelAvailable(StampKernel kernel) {
    switch (kernel) {
        case StampKernel::Portable:
            return true;
        case StampKernel::Avx512:
#ifdef CALLIGRAPHY_STAMP_AVX512
            return __builtin_cpu_supports("avx512f");
#else
            return false;
#endif
    }
    return false;
}

StampKernel fastestStampKernel() {
    static const StampKernel fastest =
        stampKernelAvailable(StampKernel::Avx512) ? StampKernel::Avx512 : StampKernel::Portable;
    return fastest;
}

void drawStamp(GrayImage& canvas, const BrushStamp* from, const BrushStamp& to,
               StampKernel kernel) {
    const PixelBox box = stampBox(canvas, from, to);
    if (box.empty()) {
        return;
    }
    const UnevenCapsule tail(to.centre, to.tailTip, to.radius, to.tailRadius);
    const UnevenCapsule sweep =
        from != nullptr ? UnevenCapsule(from->centre, to.centre, from->radius, to.radius) : tail;
#ifdef CALLIGRAPHY_STAMP_AVX512
    if (kernel == StampKernel::Avx512) {
        drawAvx512(canvas, box, sweep, tail, from != nullptr);
        return;
    }
#endif
    (void)kernel;
    drawPortable(canvas, box, sweep, tail, from != nullptr);
}

}  // namespace calligraphy
