// SPDX-License-Identifier: Apache-2.0
#include "learning/brushwork.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>

#include "core/statistics.h"
#include "robot/brush.h"
#include "robot/stroke_writer.h"
#include "strokes/training_sets.h"
#include "trajectory/stroke_trajectory.h"

namespace calligraphy {

namespace {

constexpr double kFontBox = 1024.0;
// Enough real strokes for 10–90 % quantiles per station, spread over the whole class.
constexpr std::size_t kBandStrokes = 600;

// The point a fraction of the way along a polyline, by arc length.
Point2 pointAlong(const Polyline& line, const std::vector<double>& arc, double fraction) {
    const double target = fraction * arc.back();
    const auto next = std::upper_bound(arc.begin(), arc.end(), target);
    const std::size_t j =
        std::clamp<std::size_t>(static_cast<std::size_t>(next - arc.begin()), 1, line.size() - 1);
    const double span = arc[j] - arc[j - 1];
    const double t = span > 0 ? std::clamp((target - arc[j - 1]) / span, 0.0, 1.0) : 0.0;
    return {static_cast<float>(line[j - 1].x + t * (line[j].x - line[j - 1].x)),
            static_cast<float>(line[j - 1].y + t * (line[j].y - line[j - 1].y))};
}

std::vector<double> arcLengths(const Polyline& line) {
    std::vector<double> arc(line.size(), 0.0);
    for (std::size_t i = 1; i < line.size(); ++i) {
        arc[i] = arc[i - 1] + std::hypot(line[i].x - line[i - 1].x, line[i].y - line[i - 1].y);
    }
    return arc;
}

double outlineArea(const std::vector<Polyline>& polygons) {
    double area = 0;
    for (const Polyline& polygon : polygons) {
        for (std::size_t k = 0; k < polygon.size(); ++k) {
            const Point2& a = polygon[k];
            const Point2& b = polygon[(k + 1) % polygon.size()];
            area += 0.5 * (static_cast<double>(a.x) * b.y - static_cast<double>(b.x) * a.y);
        }
    }
    return std::abs(area);
}

// Every k-th of `refs`, at most `count` of them: spread over the class, not its first characters.
std::vector<StrokeRef> evenlySpread(const std::vector<StrokeRef>& refs, std::size_t count) {
    std::vector<StrokeRef> chosen;
    const std::size_t step = std::max<std::size_t>(1, refs.size() / count);
    for (std::size_t i = 0; i < refs.size() && chosen.size() < count; i += step) {
        chosen.push_back(refs[i]);
    }
    return chosen;
}

// A real stroke's median traced at one pressure, the stroke's mean width: the round pen.
// Placed in the middle of the stroke frame at true scale (1024 font units = γ); nullopt for a
// median the writer cannot draw (a single point).
std::optional<StrokeTrajectory> roundPenTrajectory(const StrokeRecord& stroke,
                                                   const WritingSetup& setup) {
    Polyline median;
    for (const Point2& p : stroke.median) {
        if (median.empty() || p.x != median.back().x || p.y != median.back().y) {
            median.push_back(p);
        }
    }
    const double length = polylineLength(median);
    if (median.size() < 2 || length <= 0) {
        return std::nullopt;
    }
    const Bounds bounds = boundsOf(median);
    const double cx = 0.5 * (bounds.minX + bounds.maxX), cy = 0.5 * (bounds.minY + bounds.maxY);
    const double widthMm =
        outlineArea(flattenOutline(stroke.outline)) / length * setup.mapping.gamma / kFontBox;
    const double pressure =
        std::clamp(depthForRadius(setup.brush, 0.5 * widthMm) / setup.mapping.depthPerPressure, 0.0,
                   kMaxPressure);
    StrokeTrajectory trajectory;
    trajectory.order = PointOrder::AsGiven;
    for (const Point2& p : median) {
        trajectory.points.push_back({std::clamp(0.5 + (p.x - cx) / kFontBox, 0.0, 1.0),
                                     std::clamp(0.5 + (p.y - cy) / kFontBox, 0.0, 1.0), pressure});
    }
    return trajectory;
}

}  // namespace

double widthStationFraction(int station) {
    return (station + 0.5) / kWidthStations;
}

double outlineWidthAt(const Point2& point, const std::vector<Polyline>& polygons) {
    double nearest = std::numeric_limits<double>::infinity();
    for (const Polyline& polygon : polygons) {
        for (std::size_t k = 0; k < polygon.size(); ++k) {
            const Point2& a = polygon[k];
            const Point2& b = polygon[(k + 1) % polygon.size()];
            const double ex = b.x - a.x, ey = b.y - a.y;
            const double span = ex * ex + ey * ey;
            const double t =
                span > 0
                    ? std::clamp(((point.x - a.x) * ex + (point.y - a.y) * ey) / span, 0.0, 1.0)
                    : 0.0;
            nearest = std::min(nearest, std::hypot(a.x + t * ex - point.x, a.y + t * ey - point.y));
        }
    }
    return std::isfinite(nearest) ? 2 * nearest : 0.0;
}

WidthProfileMm realWidthProfile(const StrokeRecord& stroke, double mmPerUnit) {
    WidthProfileMm profile{};
    if (stroke.median.size() < 2) {
        return profile;
    }
    const std::vector<Polyline> polygons = flattenOutline(stroke.outline);
    const std::vector<double> arc = arcLengths(stroke.median);
    for (int k = 0; k < kWidthStations; ++k) {
        profile[static_cast<std::size_t>(k)] =
            outlineWidthAt(pointAlong(stroke.median, arc, widthStationFraction(k)), polygons) *
            mmPerUnit;
    }
    return profile;
}

WidthBand widthBandOf(const std::vector<WidthProfileMm>& profiles) {
    WidthBand band;
    if (profiles.empty()) {
        return band;
    }
    for (std::size_t k = 0; k < kWidthStations; ++k) {
        std::vector<double> at;
        for (const WidthProfileMm& profile : profiles) {
            at.push_back(profile[k]);
        }
        band.low[k] = quantile(at, 0.1);
        band.median[k] = quantile(at, 0.5);
        band.high[k] = quantile(at, 0.9);
    }
    band.measured = true;
    return band;
}

double widthAgreement(const WidthProfileMm& profile, const WidthBand& band) {
    if (!band.measured) {
        return 1.0;
    }
    int inside = 0;
    for (std::size_t k = 0; k < kWidthStations; ++k) {
        inside += profile[k] >= band.low[k] && profile[k] <= band.high[k] ? 1 : 0;
    }
    return static_cast<double>(inside) / kWidthStations;
}

double widthProfileExcess(const WidthProfileMm& profile, const WidthBand& band) {
    if (!band.measured) {
        return 0.0;
    }
    double sum = 0;
    for (std::size_t k = 0; k < kWidthStations; ++k) {
        const double w = std::max(profile[k], kWidthFloorMm);
        const double low = std::max(band.low[k], kWidthFloorMm);
        const double high = std::max(band.high[k], low);
        sum += std::max({0.0, std::log(low / w), std::log(w / high)});
    }
    return sum / kWidthStations;
}

bool isInkBlob(double peakWidthMm, double centreLineMm, const BlobLimits& limits) {
    if (limits.peakWidthHighMm > 0 &&
        peakWidthMm > limits.peakWidthHighMm * (1 + kBlobPeakMargin)) {
        return true;
    }
    return limits.elongationLow > 0 && peakWidthMm > 0 &&
           centreLineMm / peakWidthMm < limits.elongationLow * (1 - kBlobElongationMargin);
}

double inkOverlap(const GrayImage& a, const GrayImage& b) {
    if (a.width != b.width || a.height != b.height) {
        return 0.0;
    }
    std::size_t both = 0, either = 0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) {
        const bool inkA = a.pixels[i] > 0.5f, inkB = b.pixels[i] > 0.5f;
        both += inkA && inkB ? 1 : 0;
        either += inkA || inkB ? 1 : 0;
    }
    return either > 0 ? static_cast<double>(both) / static_cast<double>(either) : 0.0;
}

double shapeFidelity(const GrayImage& sample, const std::vector<GrayImage>& real) {
    double best = 0;
    for (const GrayImage& shape : real) {
        best = std::max(best, inkOverlap(sample, shape));
    }
    return best;
}

ShapeSet::ShapeSet(const std::vector<GrayImage>& shapes) {
    if (shapes.empty()) {
        return;
    }
    width_ = shapes.front().width;
    height_ = shapes.front().height;
    words_ = (static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_) + 63) / 64;
    for (const GrayImage& shape : shapes) {
        if (shape.width != width_ || shape.height != height_) {
            throw std::invalid_argument("ShapeSet: shapes of different sizes");
        }
        const std::vector<std::uint64_t> packed = pack(shape);
        bits_.insert(bits_.end(), packed.begin(), packed.end());
    }
    count_ = shapes.size();
}

std::vector<std::uint64_t> ShapeSet::pack(const GrayImage& image) const {
    std::vector<std::uint64_t> packed(words_, 0);
    for (std::size_t i = 0; i < image.pixels.size(); ++i) {
        if (image.pixels[i] > 0.5f) {
            packed[i / 64] |= std::uint64_t{1} << (i % 64);
        }
    }
    return packed;
}

double ShapeSet::nearestOverlap(const GrayImage& image) const {
    if (count_ == 0 || image.width != width_ || image.height != height_) {
        return 0.0;
    }
    const std::vector<std::uint64_t> sample = pack(image);
    double best = 0;
    for (std::size_t s = 0; s < count_; ++s) {
        const std::uint64_t* shape = bits_.data() + s * words_;
        int both = 0, either = 0;
        for (std::size_t w = 0; w < words_; ++w) {
            both += __builtin_popcountll(sample[w] & shape[w]);
            either += __builtin_popcountll(sample[w] | shape[w]);
        }
        // The same division inkOverlap makes, so that both give the same bits.
        if (either > 0) {
            best = std::max(best, static_cast<double>(both) / static_cast<double>(either));
        }
    }
    return best;
}

namespace {

// The width band and the blob limits from the same outlines, spread over the class.
void measureOutlines(const StrokeDataset& dataset, StrokeClass stroke, double gammaMm,
                     WidthBand& band, BlobLimits& blob) {
    const double mmPerUnit = gammaMm / kFontBox;
    std::vector<WidthProfileMm> profiles;
    std::vector<double> peaks, elongations;
    for (const StrokeRef& ref :
         evenlySpread(dataset.strokesOf(stroke, Split::Train), kBandStrokes)) {
        const StrokeRecord& record = dataset.stroke(ref);
        if (record.median.size() < 2) {
            continue;
        }
        profiles.push_back(realWidthProfile(record, mmPerUnit));
        const BlobLimits own = blobLimitsOf(record, mmPerUnit);
        if (own.peakWidthHighMm > 0) {
            peaks.push_back(own.peakWidthHighMm);
            elongations.push_back(own.elongationLow);
        }
    }
    band = widthBandOf(profiles);
    if (!peaks.empty()) {
        blob.peakWidthHighMm = quantile(peaks, 0.95);
        blob.elongationLow = quantile(elongations, 0.05);
    }
}

}  // namespace

BlobLimits blobLimitsOf(const StrokeRecord& stroke, double mmPerUnit) {
    BlobLimits limits;
    if (stroke.median.size() < 2) {
        return limits;
    }
    const std::vector<Polyline> polygons = flattenOutline(stroke.outline);
    for (const Point2& m : stroke.median) {
        limits.peakWidthHighMm =
            std::max(limits.peakWidthHighMm, outlineWidthAt(m, polygons) * mmPerUnit);
    }
    if (limits.peakWidthHighMm > 0) {
        limits.elongationLow = polylineLength(stroke.median) * mmPerUnit / limits.peakWidthHighMm;
    }
    return limits;
}

BrushworkReference measureBrushworkReference(const StrokeDataset& dataset, StrokeClass stroke,
                                             double gammaMm) {
    BrushworkReference reference;
    const double mmPerUnit = gammaMm / kFontBox;
    measureOutlines(dataset, stroke, gammaMm, reference.widthBand, reference.blob);

    if (!isLearnable(dataset, stroke)) {
        return reference;  // too few strokes for a test set: widths and blob limits only
    }
    const ClassSelection selection = selectClassSamples(dataset, stroke);
    const std::vector<SampleSpec>& test = selection.test;
    reference.realShapes = renderSamples(dataset, test);
    std::vector<SampleSpec> training;
    for (const StrokeRef& ref :
         evenlySpread(dataset.strokesOf(stroke, Split::Train), kFitnessShapes)) {
        training.push_back({ref, std::nullopt});
    }
    reference.trainingShapes = ShapeSet(renderSamples(dataset, training));
    WritingSetup setup = defaultWritingSetup();
    setup.mapping.gamma = gammaMm;
    const std::unique_ptr<StrokeWriter> pen = makeStrokeWriter(WriterKind::Kinematic, setup);
    double agreementSum = 0, fidelitySum = 0;
    int traced = 0;
    for (const SampleSpec& spec : test) {
        const StrokeRecord& record = dataset.stroke(spec.source);
        agreementSum += widthAgreement(realWidthProfile(record, mmPerUnit), reference.widthBand);
        if (const auto trajectory = roundPenTrajectory(record, setup)) {
            const WrittenStroke written = pen->write(*trajectory, 0);
            fidelitySum += shapeFidelity(written.scored, reference.realShapes);
            ++traced;
        }
    }
    if (!test.empty()) {
        reference.realWidthAgreement = agreementSum / static_cast<double>(test.size());
    }
    if (traced > 0) {
        reference.roundPenFidelity = fidelitySum / traced;
    }
    return reference;
}

}  // namespace calligraphy
