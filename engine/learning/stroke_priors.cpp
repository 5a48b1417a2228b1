// SPDX-License-Identifier: Apache-2.0
#include "learning/stroke_priors.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "core/statistics.h"
#include "learning/median_table.h"
#include "learning/stroke_type_check.h"
#include "robot/brush.h"
#include "strokes/training_sets.h"
#include "trajectory/smooth_path.h"

namespace calligraphy {

namespace {

constexpr double kFontBox = 1024.0;
constexpr std::size_t kMaxMedians = 120;
constexpr int kMotionSamples = 160;

// How many of the first n points lie closer than √nearSquared to (px, py). Cloned for AVX-512
// (eight doubles an instruction, dispatched at load time): the class fitness's per-sample hot
// spot. A count of exact comparisons, so every clone returns the same.
__attribute__((target_clones("avx512f", "default"))) int pointsWithin(
    const double* x, const double* y, std::size_t n, double px, double py, double nearSquared) {
    int hits = 0;
    for (std::size_t j = 0; j < n; ++j) {
        const double dx = px - x[j], dy = py - y[j];
        hits += dx * dx + dy * dy < nearSquared ? 1 : 0;
    }
    return hits;
}

// Twice the largest distance from a median point to the outline's edges: the stroke's widest
// place (the median runs down the middle of the ink).
double peakWidth(const StrokeRecord& record) {
    const std::vector<Polyline> polygons = flattenOutline(record.outline);
    double widest = 0;
    for (const Point2& m : record.median) {
        widest = std::max(widest, outlineWidthAt(m, polygons));
    }
    return widest;
}

}  // namespace

PathShape pathShape(const std::vector<double>& x, const std::vector<double>& y) {
    const auto [minX, maxX] = std::minmax_element(x.begin(), x.end());
    const auto [minY, maxY] = std::minmax_element(y.begin(), y.end());
    const double cx = 0.5 * (*minX + *maxX), cy = 0.5 * (*minY + *maxY);
    const double scale = std::max({*maxX - *minX, *maxY - *minY, 1e-9});
    std::vector<double> arc(x.size(), 0.0);
    for (std::size_t i = 1; i < x.size(); ++i) {
        arc[i] = arc[i - 1] + std::hypot(x[i] - x[i - 1], y[i] - y[i - 1]);
    }
    PathShape shape;
    std::size_t segment = 0;
    for (int k = 0; k < kShapePoints; ++k) {
        const double target = arc.back() * k / (kShapePoints - 1);
        while (segment + 2 < x.size() && arc[segment + 1] < target) {
            ++segment;
        }
        const std::size_t next = std::min(segment + 1, x.size() - 1);
        const double span = arc[next] - arc[segment];
        const double t = span > 0 ? std::clamp((target - arc[segment]) / span, 0.0, 1.0) : 0.0;
        shape.x.push_back((x[segment] + t * (x[next] - x[segment]) - cx) / scale);
        shape.y.push_back((y[segment] + t * (y[next] - y[segment]) - cy) / scale);
    }
    return shape;
}

StrokePriors measureStrokePriors(const StrokeDataset& dataset, StrokeClass stroke, double gammaMm) {
    StrokePriors priors;
    priors.stroke = stroke;
    const std::vector<StrokeRef>& refs = dataset.strokesOf(stroke, Split::Train);
    std::vector<double> lengths, aspects, widths, peaks;
    const double mmPerUnit = gammaMm / kFontBox;
    for (std::size_t i = 0; i < refs.size(); ++i) {
        const StrokeRecord& record = dataset.stroke(refs[i]);
        const Bounds bounds = boundsOf(record.outline.points);
        const double w = bounds.width() * mmPerUnit, h = bounds.height() * mmPerUnit;
        lengths.push_back(std::max(w, h));
        aspects.push_back(w / std::max(h, 1e-6));
        double area = 0;
        for (const Polyline& polygon : flattenOutline(record.outline)) {
            for (std::size_t k = 0; k < polygon.size(); ++k) {
                const Point2& a = polygon[k];
                const Point2& b = polygon[(k + 1) % polygon.size()];
                area += 0.5 * (static_cast<double>(a.x) * b.y - static_cast<double>(b.x) * a.y);
            }
        }
        const double medianLength = polylineLength(record.median);
        if (medianLength > 0) {
            widths.push_back(std::abs(area) / medianLength * mmPerUnit);
        }
        peaks.push_back(peakWidth(record) * mmPerUnit);
        // Spread evenly over the class, so the shapes are not all from the first characters.
        if (priors.medians.size() < kMaxMedians &&
            i % std::max<std::size_t>(1, refs.size() / kMaxMedians) == 0 &&
            record.median.size() >= 2) {
            std::vector<double> x, y;
            for (const Point2& p : record.median) {
                x.push_back(p.x);
                y.push_back(p.y);
            }
            priors.medians.push_back(pathShape(x, y));
        }
    }
    if (!lengths.empty()) {
        priors.lengthLowMm = quantile(lengths, 0.05);
        priors.lengthHighMm = quantile(lengths, 0.95);
        priors.aspectLow = quantile(aspects, 0.05);
        priors.aspectHigh = quantile(aspects, 0.95);
    }
    if (!widths.empty()) {
        priors.widthLowMm = quantile(widths, 0.05);
        priors.widthHighMm = quantile(widths, 0.95);
    }
    if (!peaks.empty()) {
        priors.peakWidthHighMm = quantile(peaks, 0.95);
    }
    std::vector<double> turnings;
    for (const PathShape& median : priors.medians) {
        turnings.push_back(totalTurning(median));
    }
    if (!turnings.empty()) {
        priors.turningHigh = quantile(turnings, 0.95);
    }
    std::vector<SampleSpec> test = selectClassSamples(dataset, stroke).test;
    test.resize(std::min<std::size_t>(test.size(), 25));
    priors.realDiversity = meanPairwiseDifference(renderSamples(dataset, test));
    priors.brushwork = measureBrushworkReference(dataset, stroke, gammaMm);
    return priors;
}

double strokeBoxScale(const StrokePriors& priors, double gammaMm) {
    // The ink reaches past the points by the brush's radius: a box of 85 % of the longest real
    // strokes keeps the written length within them.
    return std::clamp(0.85 * priors.lengthHighMm / gammaMm, 0.1, 1.0);
}

std::vector<HeadingRange> segmentHeadingRanges(const StrokePriors& priors, int points,
                                               double margin) {
    constexpr double kPi = 3.14159265358979323846;
    if (priors.medians.empty() || points < 2) {
        return {};
    }
    // A shape's points are evenly spaced along it: the place at a fraction of its length.
    const auto at = [](const PathShape& shape, double fraction) {
        const double index = fraction * (kShapePoints - 1);
        const auto i = static_cast<std::size_t>(std::min(index, kShapePoints - 1.0 - 1e-9));
        const double t = index - static_cast<double>(i);
        return std::pair<double, double>{shape.x[i] + t * (shape.x[i + 1] - shape.x[i]),
                                         shape.y[i] + t * (shape.y[i + 1] - shape.y[i])};
    };
    const int segments = points - 1;
    std::vector<HeadingRange> ranges;
    for (int s = 0; s < segments; ++s) {
        std::vector<double> headings;
        double sumSin = 0, sumCos = 0;
        for (const PathShape& median : priors.medians) {
            const auto [ax, ay] = at(median, static_cast<double>(s) / segments);
            const auto [bx, by] = at(median, static_cast<double>(s + 1) / segments);
            const double heading = std::atan2(by - ay, bx - ax);
            headings.push_back(heading);
            sumSin += std::sin(heading);
            sumCos += std::cos(heading);
        }
        const double centre = std::atan2(sumSin, sumCos);
        for (double& heading : headings) {
            heading = std::remainder(heading - centre, 2 * kPi);
        }
        double low = quantile(headings, 0.1) - margin, high = quantile(headings, 0.9) + margin;
        if (high - low > 2 * kPi) {
            low = -kPi;
            high = kPi;
        }
        ranges.push_back({centre + low, centre + high});
    }
    return ranges;
}

double directionAgreement(const PathShape& shape, const StrokePriors& priors) {
    return MedianTable(priors.medians).directionAgreement(shape);
}

double extentExcess(double widthMm, double heightMm, double strokeWidthMm,
                    const StrokePriors& priors, double margin) {
    const auto outside = [margin](double value, double low, double high) {
        low *= 1 + margin;
        high *= 1 - margin;
        if (!(low > 0 && high > 0 && value > 0)) {
            return 0.0;
        }
        return std::max({0.0, std::log(low / value), std::log(value / high)});
    };
    const double length = std::max(widthMm, heightMm);
    const double aspect = widthMm / std::max(heightMm, 1e-6);
    return outside(length, priors.lengthLowMm, priors.lengthHighMm) +
           outside(aspect, priors.aspectLow, priors.aspectHigh) +
           outside(strokeWidthMm, priors.widthLowMm, priors.widthHighMm);
}

double totalTurning(const PathShape& shape) {
    double turning = 0;
    for (std::size_t i = 2; i < shape.x.size(); ++i) {
        const double ax = shape.x[i - 1] - shape.x[i - 2], ay = shape.y[i - 1] - shape.y[i - 2];
        const double bx = shape.x[i] - shape.x[i - 1], by = shape.y[i] - shape.y[i - 1];
        if ((ax != 0 || ay != 0) && (bx != 0 || by != 0)) {
            turning += std::abs(std::atan2(ax * by - ay * bx, ax * bx + ay * by));
        }
    }
    return turning;
}

double turningExcess(double turning, const StrokePriors& priors) {
    // A floor of a quarter turn: a class of straight strokes still lets a stroke bend a little.
    const double high = std::max(priors.turningHigh, 0.5 * 3.14159265358979323846);
    return turning > high ? std::log(turning / high) : 0.0;
}

double peakWidthExcess(double peakWidthMm, const StrokePriors& priors, double margin) {
    const double high = priors.peakWidthHighMm * (1 - margin);
    return high > 0 && peakWidthMm > high ? std::log(peakWidthMm / high) : 0.0;
}

StrokeMotion measureStrokeMotion(const StrokeTrajectory& trajectory, const WritingSetup& setup) {
    return measureStrokeMotion(SmoothPath(orderedPoints(trajectory)), setup);
}

StrokeMotion measureStrokeMotion(const SmoothPath& path, const WritingSetup& setup) {
    const StrokeToBoard& mapping = setup.mapping;
    std::vector<double> x(kMotionSamples), y(kMotionSamples), radius(kMotionSamples),
        arc(kMotionSamples), inkRadius(kMotionSamples);
    double radiusSum = 0, radiusPeak = 0;
    int inked = 0;
    for (int i = 0; i < kMotionSamples; ++i) {
        const double s = path.length() * i / (kMotionSamples - 1);
        const TrajectoryPoint p = path.at(s);
        const auto k = static_cast<std::size_t>(i);
        x[k] = p.x * mapping.gamma;
        y[k] = p.y * mapping.gamma;
        arc[k] = s * mapping.gamma;
        // At least half a millimetre: a dry or barely pressed tip still marks where it went.
        const double r = footprintRadius(setup.brush, mapping.depthPerPressure * p.pressure);
        inkRadius[k] = r;
        if (r > 0) {
            radiusSum += r;
            radiusPeak = std::max(radiusPeak, r);
            ++inked;
        }
        radius[k] = std::max(0.5, r);
    }
    StrokeMotion motion;
    motion.pathMm = arc.back();
    // Sample i retraces when an earlier sample j, more than a brush width back along the path,
    // lies within half a radius of it. The arc length grows with j, so the j far enough back
    // are a prefix, found by bisection on the same test; the distance test over that prefix
    // then runs without branches (vectorised: this is the class fitness's per-sample hot spot).
    for (std::size_t i = 1; i < x.size(); ++i) {
        const double reach = 2 * radius[i], near = 0.25 * radius[i] * radius[i];
        const std::size_t back = static_cast<std::size_t>(
            std::partition_point(arc.begin(), arc.begin() + static_cast<std::ptrdiff_t>(i),
                                 [&](double a) { return arc[i] - a > reach; }) -
            arc.begin());
        if (pointsWithin(x.data(), y.data(), back, x[i], y[i], near) == 0) {
            motion.centreLineMm += arc[i] - arc[i - 1];
        }
    }
    motion.shape = pathShape(x, y);
    motion.strokeWidthMm = inked > 0 ? 2 * radiusSum / inked : 0.0;
    motion.peakWidthMm = 2 * radiusPeak;
    for (int station = 0; station < kWidthStations; ++station) {
        const double at = widthStationFraction(station) * (kMotionSamples - 1);
        const auto i = static_cast<std::size_t>(at);
        const double t = at - static_cast<double>(i);
        motion.widthProfileMm[static_cast<std::size_t>(station)] =
            2 *
            (inkRadius[i] + t * (inkRadius[std::min(i + 1, inkRadius.size() - 1)] - inkRadius[i]));
    }
    return motion;
}

}  // namespace calligraphy
