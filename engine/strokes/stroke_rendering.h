// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <vector>

#include "core/gray_image.h"
#include "strokes/augmentation.h"
#include "strokes/normalization.h"
#include "strokes/outline.h"

namespace calligraphy {

/// Where font units land on a raster: pixel x = (x − minX)·scale + margin,
/// pixel y = (maxY − y)·scale + margin (rows grow downwards, font y upwards).
struct RasterFrame {
    double minX = 0, maxY = 0, scale = 1, margin = 0;
    double pixelX(double x) const { return (x - minX) * scale + margin; }
    double pixelY(double y) const { return (maxY - y) * scale + margin; }
    double fontX(double px) const { return minX + (px - margin) / scale; }
    double fontY(double py) const { return maxY - (py - margin) / scale; }
};

/// Rasterises filled outlines (font units) anti-aliased into a white-on-black canvas whose
/// longer side is `resolution` pixels plus a margin, framing exactly the outlines' bounds.
/// `thicknessUnits` moves the edge outwards (or inwards when negative); geometric changes
/// must already be applied to the polygons. `frame`, when given, receives the mapping.
GrayImage rasterizeOutlines(const std::vector<Polyline>& polygons, int resolution,
                            double thicknessUnits = 0, RasterFrame* frame = nullptr);

/// The image of one stroke as it is scored: outline → (augmentation) → high-resolution
/// anti-aliased fill → the one normalisation (normalizeInkImage).
GrayImage renderStrokeImage(const OutlinePath& outline, const Augmentation& augmentation = {},
                            const NormalizationSpec& spec = {});

/// Applies the geometric part of an augmentation to flattened polygons, about their centre.
std::vector<Polyline> transformPolygons(std::vector<Polyline> polygons,
                                        const Augmentation& augmentation);

}  // namespace calligraphy
