// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <array>
#include <vector>

#include "learning/stroke_priors.h"

namespace calligraphy {

struct SampleMeasure;

/// What differs between two hands writing the same stroke well: how long it runs, how heavy
/// the brush, which way it slants. The style descriptor of the class fitness's style variants
/// (learning/style_archive.h, the paper's Fig. 11).
struct StrokeStyle {
    double lengthMm = 0;  ///< the ink's longer side at true scale
    double widthMm = 0;   ///< the brush's mean width along the path
    double slant = 0;     ///< heading of the chord from the path's start to its end, rad (y up)
};

/// What a style can be at all, so that a file holding one outside is refused as damaged: a
/// stroke at most a metre long (beyond any board an arm of the studio reaches), a brush mark at
/// most 100 mm wide (beyond any brush), a heading in [−π, π] (atan2's range).
inline constexpr double kMaxStyleLengthMm = 1000;
inline constexpr double kMaxStyleWidthMm = 100;

/// Heading of the chord from a shape's first point to its last, rad (StrokeStyle::slant).
double chordHeading(const PathShape& shape);

/// The mean style of the written samples among `samples` (an unwritten one, score 0 and no
/// ink, is left out; all unwritten: a zero style).
StrokeStyle styleOfSamples(const std::vector<SampleMeasure>& samples);

/// How a class's real strokes spread in each style dimension: length and width from the
/// StrokePriors' 5–95 % ranges, slant from the 10–90 % range of the medians' chord headings
/// about their circular mean. Never narrower than a floor (2 mm, 0.5 mm, 5°), so that a class
/// whose real strokes barely differ in one dimension does not make noise look like style.
struct StyleSpread {
    double lengthLowMm = 0, lengthHighMm = 1;
    double widthLowMm = 0, widthHighMm = 1;
    double slantCentre = 0, slantLow = -1, slantHigh = 1;  ///< low, high: about the centre
};
StyleSpread styleSpread(const StrokePriors& priors);

/// A style in units of the real strokes' ranges: 0 … 1 spans the class's real range in each
/// dimension (values outside are styles beyond the real strokes').
std::array<double, 3> styleCoordinates(const StrokeStyle& style, const StyleSpread& spread);
/// Euclidean distance between two styles in those units: 1 is as far apart as the class's real
/// strokes reach in one dimension.
double styleDistance(const StrokeStyle& a, const StrokeStyle& b, const StyleSpread& spread);

}  // namespace calligraphy
