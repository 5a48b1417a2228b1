// SPDX-License-Identifier: Apache-2.0
#pragma once

#include "robot/stroke_writer.h"
#include "strokes/stroke_dataset.h"
#include "trajectory/stroke_trajectory.h"

namespace calligraphy {

/// The galleries' blob check (learning/brushwork.h: isInkBlob) for a stroke of a written
/// character: its widest place and the centre line it inks, as `setup` writes it in the
/// character box, against the glyph's own stroke at that box's scale (the 1024-unit em square
/// as the box) — more than kGlyphBlobPeakFactor × the glyph's widest place, or less than
/// kGlyphBlobElongationFactor × its elongation. The glyph rather than the type's real 5–95 %
/// range, because a dense character's strokes are shorter than most of their type's (a short
/// 横 of 爝 is no blob); wider margins than the galleries' because the brush's belly lays
/// 18–25 % more than the outline's width even where it follows the glyph exactly (measured on
/// 爝's strokes placed along their medians) and its round ends shorten the centre line.
inline constexpr double kGlyphBlobPeakFactor = 1.5;
inline constexpr double kGlyphBlobElongationFactor = 0.5;
bool placedStrokeIsBlob(const StrokeTrajectory& placed, const StrokeRecord& glyphStroke,
                        const WritingSetup& setup);

}  // namespace calligraphy
