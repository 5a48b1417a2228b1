// SPDX-License-Identifier: Apache-2.0
#include "evaluation/graded_strokes.h"

#include <cmath>

#include <opencv2/imgproc.hpp>

#include "core/opencv_image.h"
#include "core/random.h"
#include "strokes/normalization.h"
#include "strokes/stroke_rendering.h"
#include "strokes/training_sets.h"

namespace calligraphy {

const char* gradeName(Grade grade) {
    switch (grade) {
        case Grade::Poor:
            return "poor";
        case Grade::Acceptable:
            return "acceptable";
        case Grade::Good:
            return "good";
    }
    return "?";
}

namespace {

constexpr int kResolution = 240;  // as stroke_rendering's scored images

double signedUniform(Random& random, double low, double high) {
    const double magnitude = random.uniform(low, high);
    return random.uniform() < 0.5 ? -magnitude : magnitude;
}

// The stroke's main axis (from the second moments of its outline points), its centre and
// half its length along that axis: what "across the stroke" means for cutting and bending.
struct Axis {
    double cx, cy, ux, uy, halfLength;
};

Axis mainAxis(const std::vector<Polyline>& polygons) {
    std::vector<Point2> all;
    for (const Polyline& polygon : polygons) {
        all.insert(all.end(), polygon.begin(), polygon.end());
    }
    // Principal direction from the second moments of the outline points.
    double mx = 0, my = 0;
    for (const Point2& p : all) {
        mx += p.x;
        my += p.y;
    }
    mx /= static_cast<double>(all.size());
    my /= static_cast<double>(all.size());
    double sxx = 0, syy = 0, sxy = 0;
    for (const Point2& p : all) {
        sxx += (p.x - mx) * (p.x - mx);
        syy += (p.y - my) * (p.y - my);
        sxy += (p.x - mx) * (p.y - my);
    }
    const double angle = 0.5 * std::atan2(2 * sxy, sxx - syy);
    const double ux = std::cos(angle), uy = std::sin(angle);
    double low = 0, high = 0;
    for (const Point2& p : all) {
        const double t = (p.x - mx) * ux + (p.y - my) * uy;
        low = std::min(low, t);
        high = std::max(high, t);
    }
    return {mx + 0.5 * (low + high) * ux, my + 0.5 * (low + high) * uy, ux, uy, 0.5 * (high - low)};
}

std::vector<Polyline> bend(std::vector<Polyline> polygons, double fraction) {
    const Axis axis = mainAxis(polygons);
    for (Polyline& polygon : polygons) {
        for (Point2& p : polygon) {
            const double t =
                ((p.x - axis.cx) * axis.ux + (p.y - axis.cy) * axis.uy) / axis.halfLength;
            const double offset = fraction * 2 * axis.halfLength * (1 - t * t);  // a parabola arc
            p.x = static_cast<float>(p.x - offset * axis.uy);
            p.y = static_cast<float>(p.y + offset * axis.ux);
        }
    }
    return polygons;
}

// Keeps the polygon points' raster only where `keep(t)` holds, t ∈ [−1, 1] along the axis.
template <typename Keep>
GrayImage cutAlongAxis(const std::vector<Polyline>& polygons, Keep keep) {
    RasterFrame frame;
    GrayImage canvas = rasterizeOutlines(polygons, kResolution, 0, &frame);
    const Axis axis = mainAxis(polygons);
    for (int y = 0; y < canvas.height; ++y) {
        for (int x = 0; x < canvas.width; ++x) {
            const double fx = frame.fontX(x + 0.5), fy = frame.fontY(y + 0.5);
            const double t =
                ((fx - axis.cx) * axis.ux + (fy - axis.cy) * axis.uy) / axis.halfLength;
            if (!keep(t)) {
                canvas.at(x, y) = 0.0f;
            }
        }
    }
    return canvas;
}

GrayImage blob(Random& random) {
    GrayImage canvas(256, 256, 0.0f);
    cv::Mat mat = asMat(canvas);
    const int count = 1 + static_cast<int>(random.below(3));
    for (int i = 0; i < count; ++i) {
        const cv::Point centre(static_cast<int>(random.uniform(70, 186)),
                               static_cast<int>(random.uniform(70, 186)));
        const cv::Size axes(static_cast<int>(random.uniform(20, 70)),
                            static_cast<int>(random.uniform(20, 70)));
        cv::ellipse(mat, centre, axes, random.uniform(0, 180), 0, 360, cv::Scalar(1.0), cv::FILLED,
                    cv::LINE_AA);
    }
    return canvas;
}

GrayImage scribble(Random& random) {
    GrayImage canvas(256, 256, 0.0f);
    cv::Mat mat = asMat(canvas);
    std::vector<cv::Point> points;
    const int count = 4 + static_cast<int>(random.below(5));
    for (int i = 0; i < count; ++i) {
        points.emplace_back(static_cast<int>(random.uniform(20, 236)),
                            static_cast<int>(random.uniform(20, 236)));
    }
    cv::polylines(mat, points, false, cv::Scalar(1.0), static_cast<int>(random.uniform(8, 22)),
                  cv::LINE_AA);
    return canvas;
}

struct Range {
    double low, high;
};

// The stroke rotated, sheared (each by a magnitude in its range, either sign) and scaled
// along each axis (by a factor in `scale`), rendered as scored.
GrayImage warpedImage(const std::vector<Polyline>& polygons, Random& random, Range rotation,
                      Range shear, Range scale) {
    Augmentation warp;
    warp.rotationDegrees = signedUniform(random, rotation.low, rotation.high);
    warp.shear = signedUniform(random, shear.low, shear.high);
    warp.scaleX = random.uniform(scale.low, scale.high);
    warp.scaleY = random.uniform(scale.low, scale.high);
    return normalizeInkImage(rasterizeOutlines(transformPolygons(polygons, warp), kResolution));
}

// One moderately distorted copy of a real test stroke, kind chosen by `index`.
GradedStroke acceptableStroke(const StrokeDataset& dataset, StrokeRef source, std::size_t index,
                              Random& random) {
    const std::vector<Polyline> polygons = flattenOutline(dataset.stroke(source).outline);
    GradedStroke item{Grade::Acceptable, "", source, {}};
    switch (index % 3) {
        case 0: {
            item.kind = "warp";
            item.image = warpedImage(polygons, random, {10, 18}, {0.2, 0.35}, {0.8, 1.25});
            break;
        }
        case 1: {
            item.kind = "thickness";
            // Thickened by 10–16 units per side, or (one time in three) thinned by 4–7: thin
            // strokes such as 横 are only 30–40 units wide, so thinning more would erase them.
            const double change =
                random.uniform() < 2.0 / 3 ? random.uniform(10, 16) : -random.uniform(4, 7);
            item.image = normalizeInkImage(rasterizeOutlines(polygons, kResolution, change));
            break;
        }
        default:
            item.kind = "bend";
            item.image = normalizeInkImage(
                rasterizeOutlines(bend(polygons, signedUniform(random, 0.06, 0.10)), kResolution));
            break;
    }
    return item;
}

// One badly written, broken or wrong stroke, kind chosen by `index`.
GradedStroke poorStroke(const StrokeDataset& dataset, StrokeRef source, std::size_t index,
                        const std::vector<StrokeRef>& otherClasses, Random& random) {
    const std::vector<Polyline> polygons = flattenOutline(dataset.stroke(source).outline);
    GradedStroke item{Grade::Poor, "", source, {}};
    switch (index % 6) {
        case 0: {
            item.kind = "strong-warp";
            item.image = warpedImage(polygons, random, {35, 80}, {0.6, 1.0}, {0.5, 1.6});
            break;
        }
        case 1: {
            item.kind = "truncated";
            const double keep = random.uniform(0.35, 0.55);
            const bool fromStart = random.uniform() < 0.5;
            item.image = normalizeInkImage(cutAlongAxis(polygons, [&](double t) {
                const double position = (t + 1) / 2;  // 0 … 1 along the axis
                return fromStart ? position <= keep : position >= 1 - keep;
            }));
            break;
        }
        case 2: {
            item.kind = "broken";
            const double gap = random.uniform(0.2, 0.3), centre = random.uniform(0.35, 0.65);
            item.image = normalizeInkImage(cutAlongAxis(
                polygons, [&](double t) { return std::abs((t + 1) / 2 - centre) > gap / 2; }));
            break;
        }
        case 3:
            item.kind = "blob";
            item.image = normalizeInkImage(blob(random));
            break;
        case 4:
            item.kind = "scribble";
            item.image = normalizeInkImage(scribble(random));
            break;
        default:
            item.kind = "other-class";
            item.source = otherClasses[random.below(otherClasses.size())];
            item.image = renderSample(dataset, {item.source, std::nullopt});
            break;
    }
    return item;
}

// Runs `make`, naming the stroke in any error (a distortion that erased the stroke, say).
template <typename Make>
GradedStroke withContext(const StrokeDataset& dataset, StrokeRef source, const char* grade,
                         Make make) {
    try {
        return make();
    } catch (const std::exception& error) {
        throw std::runtime_error(std::string(grade) + " version of " +
                                 dataset.character(source).utf8() + " stroke " +
                                 std::to_string(source.stroke) + ": " + error.what());
    }
}

}  // namespace

std::vector<GradedStroke> makeGradedStrokes(const StrokeDataset& dataset, StrokeClass stroke,
                                            std::uint64_t seed) {
    Random random(mix64(seed ^ (0x6A09E667F3BCC909ull + static_cast<std::uint64_t>(stroke))));
    const std::vector<SampleSpec> good = selectClassSamples(dataset, stroke).test;
    std::vector<StrokeRef> others;  // real test strokes of the other classes
    for (const StrokeClassInfo& info : strokeClassTable()) {
        if (info.stroke != stroke) {
            for (const SampleSpec& sample : selectClassSamples(dataset, info.stroke).test) {
                others.push_back(sample.source);
            }
        }
    }
    std::vector<GradedStroke> graded;
    for (const SampleSpec& sample : good) {
        graded.push_back({Grade::Good, "real", sample.source, renderSample(dataset, sample)});
    }
    for (std::size_t i = 0; i < good.size(); ++i) {
        graded.push_back(withContext(dataset, good[i].source, "acceptable", [&] {
            return acceptableStroke(dataset, good[i].source, i, random);
        }));
    }
    for (std::size_t i = 0; i < good.size(); ++i) {
        graded.push_back(withContext(dataset, good[i].source, "poor", [&] {
            return poorStroke(dataset, good[i].source, i, others, random);
        }));
    }
    return graded;
}

}  // namespace calligraphy
