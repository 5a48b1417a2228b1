// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <vector>

#include "core/gray_image.h"

namespace calligraphy {

/// The brush's contact footprint, a geometric model in the spirit of the virtual-brush
/// literature (Wong & Ip 2000, "Virtual brush: a model-based synthesis of Chinese calligraphy";
/// Chu & Tai 2004, "Real-time painting with an expressive virtual Chinese brush"): pressed δ mm
/// into the paper, the hairs splay into a round belly of radius r(δ) = k·δ^e around the tip,
/// and drag behind the motion as a tapering tail — a teardrop whose point trails the direction
/// of travel. Stamped densely along the path, the press at entry, the turning of the tail at a
/// fold and the shrinking of the belly at the lift shape the stroke's ends as in brushwork.
///
/// Monotone in δ by construction (r and the tail scale with r); no ink at δ ≤ 0. Parameters are
/// our choice (a real brush's k and e can be measured: `--batch calibrate`, docs/calibration.md),
/// picked so that a stroke of the paper's size at mid pressure has the proportions of the dataset's
/// Kai strokes: at δ = 2 mm the belly is ≈ 6 mm wide, against a 60 mm stroke box.
struct BrushModel {
    double radiusGain = 1.8;      ///< k, mm of radius at 1 mm depth
    double radiusExponent = 0.8;  ///< e < 1: hairs splay less per mm the deeper they go
    double tailLength = 1.3;      ///< distance of the tail's point behind the tip, × r
    double tailRadius = 0.3;      ///< radius at the tail's point, × r
    double hairLength = 25;       ///< mm: deeper than this the hairs would bottom out
};

/// r(δ) in mm; 0 for δ ≤ 0.
double footprintRadius(const BrushModel& brush, double depth);

/// The inverse of footprintRadius: the depth (mm) at which the belly's radius is `radius` mm;
/// 0 for radius ≤ 0, at most hairLength. What turns a width the simulation wrote into the depth
/// a real, calibrated brush needs for the same width.
double depthForRadius(const BrushModel& brush, double radius);

/// A real brush's measured r(δ) = k·δ^e (width = 2·k·δ^e), as `calibrate measure` fits it from
/// a photo of the test-line sheet (file format: engine/calibration/brush_profile_file.h).
struct BrushProfile {
    double radiusGain = 0;      ///< k, mm of radius at 1 mm depth (> 0)
    double radiusExponent = 0;  ///< e (> 0)
};

/// `base` with the profile's radius law; the tail and hair length stay base's (the sheet's
/// straight lines measure only the belly). InputError for k ≤ 0, e ≤ 0 or e > 3 (no brush
/// widens that fast; a fit that says so was fitted to something else).
BrushModel brushFromProfile(const BrushProfile& profile, const BrushModel& base = {});

/// The brush tip's position on the paper, in a planar frame with y up (mm), and its depth below
/// the paper surface (mm; ≤ 0 is above the paper: no contact).
struct BrushSample {
    double x = 0;
    double y = 0;
    double depth = 0;
};

/// Which part of the plane a canvas shows: pixel (c, r)'s centre is at
/// x = left + (c + 0.5)/pixelsPerMm, y = top − (r + 0.5)/pixelsPerMm (rows run down the page).
struct CanvasFrame {
    double left = 0;
    double top = 0;
    double pixelsPerMm = 1;
};

/// A box in the plane of the samples (mm, y up); empty (left > right) when nothing is in it.
struct InkBounds {
    double left = 1e300, right = -1e300, bottom = 1e300, top = -1e300;
    bool empty() const { return left > right; }
    double width() const { return right - left; }
    double height() const { return top - bottom; }
};

/// The brush along consecutive samples, with what both its ink extent and its stamping need —
/// each sample's belly radius and direction of travel — worked out once (the kinematic writer
/// asks for both, for every stroke of the learning loop).
class BrushPath {
  public:
    BrushPath(std::vector<BrushSample> samples, const BrushModel& brush);

    /// Where stamp() leaves ink, from the geometry alone (the belly and the tail of every sample
    /// in contact), so at no canvas's resolution: what a stroke's ink extent is when it is
    /// framed for scoring. Empty when no sample touches the paper.
    InkBounds inkBounds() const;

    /// Stamps the brush onto `canvas` (ink coverage, 1 = full ink, 0 = bare paper; combined by
    /// maximum, since ink over ink stays ink). Between two stamps the belly is swept exactly (a
    /// capsule whose radius varies linearly); stamps are placed every 0.75 radius of travel
    /// (1–3 px) or half a pixel of radius change, each with its tail along the local direction
    /// of motion (looked ahead over in-place presses). Edges are anti-aliased analytically from
    /// the signed distance (one pixel of ramp). Runs of samples without contact split the path
    /// into separate marks.
    void stamp(GrayImage& canvas, const CanvasFrame& frame) const;

  private:
    std::vector<BrushSample> samples_;
    BrushModel brush_;
    std::vector<double> radius_;                  ///< mm; 0 where the brush is off the paper
    std::vector<float> directionX_, directionY_;  ///< unit, in the samples' frame (y up)
};

/// BrushPath(samples, brush).stamp(canvas, frame).
void stampBrushPath(GrayImage& canvas, const CanvasFrame& frame,
                    const std::vector<BrushSample>& samples, const BrushModel& brush);

}  // namespace calligraphy
