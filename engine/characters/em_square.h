// SPDX-License-Identifier: Apache-2.0
#pragma once

#include "characters/procrustes.h"
#include "core/gray_image.h"
#include "strokes/stroke_dataset.h"

namespace calligraphy {

/// The character's frame: hanzi-writer-data's 1024-unit em box, x ∈ [0, 1024] right, y ∈ [−124,
/// 900] up. Composition works in the unit character frame u = x / 1024, v = (y + 124) / 1024
/// (the writers' stroke frame, y up); images of the em square have `pixels` rows and columns
/// with row = (900 − y)·pixels / 1024 — the one place where y turns down.
inline constexpr double kEmUnits = 1024;
inline constexpr double kEmTop = 900;
inline constexpr double kEmBottom = -124;

/// Font units → the unit character frame, and back.
PlanePoint characterFrameOf(const PlanePoint& font);
PlanePoint fontUnitsOf(const PlanePoint& characterFrame);

/// The stroke outlines filled (anti-aliased, white on black) in a pixels × pixels image of the
/// em square: the glyph as the font draws it.
GrayImage emSquareImage(const std::vector<const OutlinePath*>& outlines, int pixels);
GrayImage glyphImage(const CharacterRecord& character, int pixels);
GrayImage strokeOutlineImage(const StrokeRecord& stroke, int pixels);

}  // namespace calligraphy
