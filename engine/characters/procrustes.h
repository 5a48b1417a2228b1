// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstddef>
#include <vector>

namespace calligraphy {

/// A point of a plane in double precision (font units or the character frame; y up).
struct PlanePoint {
    double x = 0;
    double y = 0;
};

/// `count` ≥ 2 points evenly spaced by arc length along a polyline, first and last included.
/// std::invalid_argument for an empty line or count < 2; a line of zero length gives `count`
/// copies of its first point.
std::vector<PlanePoint> resampleByArcLength(const std::vector<PlanePoint>& line, int count);

/// Each vertex's arc length from the start as a fraction of the whole (0 … 1; all 0 for a line
/// of zero length).
std::vector<double> arcLengthFractions(const std::vector<PlanePoint>& line);

/// The point at arc-length fraction t ∈ [0, 1] (clamped) of a polyline.
PlanePoint pointAtFraction(const std::vector<PlanePoint>& line, double t);

/// p ↦ s·R(θ)·p + t: rotation, uniform scale and translation — no reflection, so a placed stroke
/// is never mirrored.
struct SimilarityTransform {
    double scale = 1;
    double rotation = 0;  ///< radians, counter-clockwise (y up)
    double tx = 0, ty = 0;
    PlanePoint apply(const PlanePoint& p) const;
};

/// The least-squares similarity taking from[i] onto to[i] (ordinary Procrustes analysis without
/// reflection; in complex numbers z ↦ a·z + b with a = Σ conj(f̃)·t̃ / Σ |f̃|², f̃ and t̃ centred).
/// std::invalid_argument for sizes that differ or are 0; when `from` is a single point repeated,
/// the scale is 1 and only the centroids are matched.
SimilarityTransform fitSimilarity(const std::vector<PlanePoint>& from,
                                  const std::vector<PlanePoint>& to);

/// Refines `initial` by symmetric closest-point iterations (ICP with a similarity): each round
/// pairs every transformed `from` point with its nearest `to` point and every `to` point with its
/// nearest transformed `from` point, and refits on all the pairs. Pairing both ways keeps the
/// scale from collapsing onto part of `to`, as one-way ICP does; it matches the two paths as
/// shapes, whatever their parametrisation (a model that writes its bar twice over lies on the
/// bar instead of being squeezed to a third of it). Stops early when the pairs no longer change.
SimilarityTransform refineByClosestPoints(const std::vector<PlanePoint>& from,
                                          const std::vector<PlanePoint>& to,
                                          SimilarityTransform initial, int iterations);

/// The index of the point of `points` nearest to `p` (points not empty).
std::size_t nearestIndex(const std::vector<PlanePoint>& points, const PlanePoint& p);

/// After fitting: RMS of the residuals over the RMS distance of `to` from its centroid (0 = a
/// perfect fit, 1 = no better than the centroid).
double relativeResidual(const std::vector<PlanePoint>& from, const std::vector<PlanePoint>& to,
                        const SimilarityTransform& transform);

}  // namespace calligraphy
