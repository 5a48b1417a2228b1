// SPDX-License-Identifier: Apache-2.0
#include "characters/procrustes.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>

namespace calligraphy {

namespace {

using Complex = std::complex<double>;

Complex complexOf(const PlanePoint& p) {
    return {p.x, p.y};
}

Complex centroid(const std::vector<PlanePoint>& points) {
    Complex sum = 0;
    for (const PlanePoint& p : points) {
        sum += complexOf(p);
    }
    return sum / static_cast<double>(points.size());
}

}  // namespace

std::vector<double> arcLengthFractions(const std::vector<PlanePoint>& line) {
    std::vector<double> fractions(line.size(), 0.0);
    for (std::size_t i = 1; i < line.size(); ++i) {
        fractions[i] = fractions[i - 1] + std::abs(complexOf(line[i]) - complexOf(line[i - 1]));
    }
    const double total = fractions.empty() ? 0.0 : fractions.back();
    if (total > 0) {
        for (double& f : fractions) {
            f /= total;
        }
    }
    return fractions;
}

PlanePoint pointAtFraction(const std::vector<PlanePoint>& line, double t) {
    if (line.empty()) {
        throw std::invalid_argument("pointAtFraction: an empty line");
    }
    const std::vector<double> fractions = arcLengthFractions(line);
    if (line.size() == 1 || fractions.back() <= 0) {
        return line.front();
    }
    t = std::clamp(t, 0.0, 1.0);
    const auto after = std::lower_bound(fractions.begin() + 1, fractions.end(), t);
    const std::size_t j =
        std::min<std::size_t>(static_cast<std::size_t>(after - fractions.begin()), line.size() - 1);
    const double span = fractions[j] - fractions[j - 1];
    const double u = span > 0 ? (t - fractions[j - 1]) / span : 0.0;
    return {line[j - 1].x + u * (line[j].x - line[j - 1].x),
            line[j - 1].y + u * (line[j].y - line[j - 1].y)};
}

std::vector<PlanePoint> resampleByArcLength(const std::vector<PlanePoint>& line, int count) {
    if (line.empty() || count < 2) {
        throw std::invalid_argument("resampleByArcLength: needs a line and at least 2 points");
    }
    std::vector<PlanePoint> result;
    result.reserve(static_cast<std::size_t>(count));
    for (int i = 0; i < count; ++i) {
        result.push_back(pointAtFraction(line, static_cast<double>(i) / (count - 1)));
    }
    return result;
}

PlanePoint SimilarityTransform::apply(const PlanePoint& p) const {
    const Complex z = std::polar(scale, rotation) * complexOf(p) + Complex(tx, ty);
    return {z.real(), z.imag()};
}

SimilarityTransform fitSimilarity(const std::vector<PlanePoint>& from,
                                  const std::vector<PlanePoint>& to) {
    if (from.empty() || from.size() != to.size()) {
        throw std::invalid_argument("fitSimilarity: two point lists of the same, non-zero size");
    }
    const Complex fromCentre = centroid(from), toCentre = centroid(to);
    Complex cross = 0;
    double energy = 0;
    for (std::size_t i = 0; i < from.size(); ++i) {
        const Complex f = complexOf(from[i]) - fromCentre, t = complexOf(to[i]) - toCentre;
        cross += std::conj(f) * t;
        energy += std::norm(f);
    }
    const Complex a = energy > 0 ? cross / energy : Complex(1, 0);
    const Complex b = toCentre - a * fromCentre;
    SimilarityTransform transform;
    transform.scale = std::abs(a);
    transform.rotation = transform.scale > 0 ? std::arg(a) : 0.0;
    transform.tx = b.real();
    transform.ty = b.imag();
    return transform;
}

std::size_t nearestIndex(const std::vector<PlanePoint>& points, const PlanePoint& p) {
    std::size_t best = 0;
    double bestDistance = 1e300;
    for (std::size_t i = 0; i < points.size(); ++i) {
        const double d = std::norm(complexOf(points[i]) - complexOf(p));
        if (d < bestDistance) {
            bestDistance = d;
            best = i;
        }
    }
    return best;
}

SimilarityTransform refineByClosestPoints(const std::vector<PlanePoint>& from,
                                          const std::vector<PlanePoint>& to,
                                          SimilarityTransform initial, int iterations) {
    std::vector<std::size_t> previous;
    for (int round = 0; round < iterations; ++round) {
        std::vector<PlanePoint> moved;
        for (const PlanePoint& p : from) {
            moved.push_back(initial.apply(p));
        }
        std::vector<PlanePoint> pairedFrom, pairedTo;
        std::vector<std::size_t> pairs;
        for (std::size_t i = 0; i < from.size(); ++i) {
            const std::size_t j = nearestIndex(to, moved[i]);
            pairedFrom.push_back(from[i]);
            pairedTo.push_back(to[j]);
            pairs.push_back(j);
        }
        for (const PlanePoint& q : to) {
            const std::size_t i = nearestIndex(moved, q);
            pairedFrom.push_back(from[i]);
            pairedTo.push_back(q);
            pairs.push_back(i);
        }
        if (pairs == previous) {
            break;
        }
        previous = std::move(pairs);
        initial = fitSimilarity(pairedFrom, pairedTo);
    }
    return initial;
}

double relativeResidual(const std::vector<PlanePoint>& from, const std::vector<PlanePoint>& to,
                        const SimilarityTransform& transform) {
    const Complex toCentre = centroid(to);
    double residual = 0, spread = 0;
    for (std::size_t i = 0; i < from.size(); ++i) {
        residual += std::norm(complexOf(transform.apply(from[i])) - complexOf(to[i]));
        spread += std::norm(complexOf(to[i]) - toCentre);
    }
    return spread > 0 ? std::sqrt(residual / spread) : 0.0;
}

}  // namespace calligraphy
