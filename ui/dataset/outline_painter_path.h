// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <QPainterPath>

#include "strokes/outline.h"

namespace calligraphy::ui {

/// The hanzi-writer-data character box in font units, as QPainter sees it: 1024 units
/// square, x to the right, and rows counted down from the box's top edge (y = 900 in font
/// units, which point up).
inline constexpr double kCharacterBoxSize = 1024.0;
inline constexpr double kCharacterBoxTop = 900.0;

/// An outline as a QPainterPath in box coordinates (x, row = 900 - y), ready to be scaled
/// into any square. Sub-paths are kept; the fill rule is winding, as in the SVG source.
QPainterPath toPainterPath(const OutlinePath& outline);

/// A font-unit point in the same box coordinates.
QPointF toBoxPoint(Point2 point);

}  // namespace calligraphy::ui
