// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "core/gray_image.h"
#include "strokes/outline.h"
#include "strokes/stroke_class.h"
#include "strokes/stroke_dataset.h"

namespace calligraphy {

/// What a calligraphy teacher looks at in a stroke besides its path, measured against the
/// class's real strokes (never one of them): its width along its length, whether it is a blob,
/// and how close its shape comes to a real stroke's. Real figures come from the dataset's
/// outlines at true scale, with the 1024-unit font box as the γ-mm stroke box.

/// Stations along a stroke at which its width is compared: the centres of kWidthStations
/// equal parts of its length. The ends themselves are left out: a median ends on the outline's
/// edge, where the distance to it falls to 0 whatever the brush did there.
inline constexpr int kWidthStations = 16;
using WidthProfileMm = std::array<double, kWidthStations>;
/// The fraction of a stroke's length at station k, (k + ½) / kWidthStations.
double widthStationFraction(int station);

/// The class's width profile: per station the 10 %, 50 % and 90 % quantiles of real strokes'
/// width there (mm) — the entry press, the body, the ending press or taper, the hook's flick.
struct WidthBand {
    WidthProfileMm low{}, median{}, high{};
    bool measured = false;  ///< false: no real strokes were measured (agreement is then 1)
};

/// Twice the distance from `point` to the nearest edge of the outline's polygons (font units):
/// the width of the ink there, for a point on the median, which runs down the middle.
double outlineWidthAt(const Point2& point, const std::vector<Polyline>& polygons);

/// A real stroke's width (mm) at the stations along its median.
WidthProfileMm realWidthProfile(const StrokeRecord& stroke, double mmPerUnit);

/// The per-station quantiles of `profiles` (measured = false when there are none).
WidthBand widthBandOf(const std::vector<WidthProfileMm>& profiles);

/// The fraction of stations at which `profile` lies inside the band (1 when it is not measured).
double widthAgreement(const WidthProfileMm& profile, const WidthBand& band);

/// How far outside the band a profile lies: the mean over stations of the log of the factor by
/// which its width misses the band (0 inside; widths below kWidthFloorMm count as that floor, so
/// a lifted brush is far from, not infinitely far from, a real stroke). 0 when not measured.
inline constexpr double kWidthFloorMm = 0.1;
double widthProfileExcess(const WidthProfileMm& profile, const WidthBand& band);

/// When a stroke's ink is a blob rather than a stroke: its widest place (the largest circle
/// inside the ink: the brush's widest belly) beyond the class's real 95 % widest place by more
/// than kBlobPeakMargin, or its elongation — the centre line it inks over its widest place —
/// below the class's real 5 % elongation (median length over widest place) by more than
/// kBlobElongationMargin. A filled ellipse, a kidney, a scrubbed spot all fail one or both.
inline constexpr double kBlobPeakMargin = 0.15;
inline constexpr double kBlobElongationMargin = 0.2;
struct BlobLimits {
    double peakWidthHighMm = 0;  ///< real strokes' 95 % widest place (0: not measured)
    double elongationLow = 0;    ///< real strokes' 5 % elongation (0: not measured)
};
bool isInkBlob(double peakWidthMm, double centreLineMm, const BlobLimits& limits);
/// One real stroke's widest place (mm: twice the largest distance from a median point to the
/// outline's edge) and elongation (median length over that), as limits: what a stroke written
/// for it is held to (a character's strokes against their glyph's). (0, 0) for a median of
/// fewer than two points.
BlobLimits blobLimitsOf(const StrokeRecord& stroke, double mmPerUnit);

/// The overlap (intersection over union of the pixels above half intensity) of two images of
/// one size, as scored (normalised: cropped to the ink, centred); 0 when both are blank.
double inkOverlap(const GrayImage& a, const GrayImage& b);
/// A sample's shape fidelity: its overlap with the nearest of `real` (0 when there is none).
double shapeFidelity(const GrayImage& sample, const std::vector<GrayImage>& real);

/// Shapes packed one bit a pixel (ink above half intensity, as inkOverlap counts it), so that
/// the class fitness can take every sample's overlap with the nearest of a few hundred real
/// strokes: 13 words a 28×28 shape, a few thousand word operations a sample.
class ShapeSet {
  public:
    ShapeSet() = default;
    /// std::invalid_argument when the shapes are not all of one size.
    explicit ShapeSet(const std::vector<GrayImage>& shapes);
    /// shapeFidelity(image, shapes), the same to the last bit; 0 for an image of another size.
    double nearestOverlap(const GrayImage& image) const;
    std::size_t size() const { return count_; }
    bool empty() const { return count_ == 0; }

  private:
    std::vector<std::uint64_t> pack(const GrayImage& image) const;
    int width_ = 0, height_ = 0;
    std::size_t words_ = 0, count_ = 0;
    std::vector<std::uint64_t> bits_;  ///< count_ × words_
};

/// What a class's written strokes are held against, from its real strokes.
struct BrushworkReference {
    WidthBand widthBand;            ///< from the training split
    double realWidthAgreement = 0;  ///< the test strokes' mean widthAgreement with it
    BlobLimits blob;                ///< from the training split
    /// Up to kShapeReferences test strokes as scored (28×28, normalised), the shapes a sample's
    /// fidelity is measured against.
    std::vector<GrayImage> realShapes;
    /// The round pen's fidelity on the same strokes: each test stroke's median traced by the
    /// studio's brush at the constant pressure that gives the stroke's mean width (the simplest
    /// writer there is), held against realShapes as a sample is. What learning must beat.
    double roundPenFidelity = 0;
    /// Up to kFitnessShapes training strokes as scored: what the class fitness holds each
    /// sample's shape against (shapeFidelityFactor). The training split, so that the fidelity
    /// the report measures on the test split is never the one learning climbed.
    ShapeSet trainingShapes;
};
inline constexpr std::size_t kShapeReferences = 100;
inline constexpr std::size_t kFitnessShapes = 300;

/// Measures the reference of `stroke` (a class or any stroke type of the dataset).
BrushworkReference measureBrushworkReference(const StrokeDataset& dataset, StrokeClass stroke,
                                             double gammaMm = 60.0);

}  // namespace calligraphy
