#pragma once

#include <vector>

#include "core/gray_image.h"
#include "strokes/augmentation.h"
#include "strokes/normalization.h"
#include "strokes/outline.h"

namespace calligraphy {

/// Rasterises filled outlines (font units) anti-aliased into a white-on-black canvas whose
/// longer side is `resolution` pixels plus a margin, framing exactly the outlines' bounds.
/// The thickness of `augmentation` is applied here, the geometry must already be.
GrayImage rasterizeOutlines(const std::vector<Polyline>& polygons, int resolution,
                            double thicknessUnits = 0);

/// The image of one stroke as it is scored: outline → (augmentation) → high-resolution
/// anti-aliased fill → the one normalisation (normalizeInkImage).
GrayImage renderStrokeImage(const OutlinePath& outline, const Augmentation& augmentation = {},
                            const NormalizationSpec& spec = {});

/// Applies the geometric part of an augmentation to flattened polygons, about their centre.
std::vector<Polyline> transformPolygons(std::vector<Polyline> polygons,
                                        const Augmentation& augmentation);

}  // namespace calligraphy
