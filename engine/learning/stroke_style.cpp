// SPDX-License-Identifier: Apache-2.0
#include "learning/stroke_style.h"

#include <algorithm>
#include <cmath>

#include "core/statistics.h"
#include "learning/stroke_fitness.h"

namespace calligraphy {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kMinLengthRangeMm = 2.0;
constexpr double kMinWidthRangeMm = 0.5;
constexpr double kMinSlantRange = 5.0 * kPi / 180.0;

// Scales x − low into units of the range, widening a range narrower than `floor` about its
// middle.
double inRange(double x, double low, double high, double floor) {
    if (high - low < floor) {
        const double middle = 0.5 * (low + high);
        low = middle - 0.5 * floor;
        high = middle + 0.5 * floor;
    }
    return (x - low) / (high - low);
}
}  // namespace

double chordHeading(const PathShape& shape) {
    if (shape.x.size() < 2) {
        return 0;
    }
    return std::atan2(shape.y.back() - shape.y.front(), shape.x.back() - shape.x.front());
}

StrokeStyle styleOfSamples(const std::vector<SampleMeasure>& samples) {
    StrokeStyle sum;
    double sinSum = 0, cosSum = 0;
    int written = 0;
    for (const SampleMeasure& m : samples) {
        if (m.score <= 0 && m.inkWidthMm <= 0 && m.inkHeightMm <= 0) {
            continue;
        }
        sum.lengthMm += std::max(m.inkWidthMm, m.inkHeightMm);
        sum.widthMm += m.strokeWidthMm;
        sinSum += std::sin(m.slant);
        cosSum += std::cos(m.slant);
        ++written;
    }
    if (written == 0) {
        return {};
    }
    return {sum.lengthMm / written, sum.widthMm / written, std::atan2(sinSum, cosSum)};
}

StyleSpread styleSpread(const StrokePriors& priors) {
    StyleSpread spread;
    spread.lengthLowMm = priors.lengthLowMm;
    spread.lengthHighMm = priors.lengthHighMm;
    spread.widthLowMm = priors.widthLowMm;
    spread.widthHighMm = priors.widthHighMm;
    if (!priors.medians.empty()) {
        double sinSum = 0, cosSum = 0;
        std::vector<double> headings;
        for (const PathShape& median : priors.medians) {
            headings.push_back(chordHeading(median));
            sinSum += std::sin(headings.back());
            cosSum += std::cos(headings.back());
        }
        spread.slantCentre = std::atan2(sinSum, cosSum);
        for (double& heading : headings) {
            heading = std::remainder(heading - spread.slantCentre, 2 * kPi);
        }
        spread.slantLow = quantile(headings, 0.1);
        spread.slantHigh = quantile(headings, 0.9);
    }
    return spread;
}

std::array<double, 3> styleCoordinates(const StrokeStyle& style, const StyleSpread& spread) {
    const double slant = std::remainder(style.slant - spread.slantCentre, 2 * kPi);
    return {inRange(style.lengthMm, spread.lengthLowMm, spread.lengthHighMm, kMinLengthRangeMm),
            inRange(style.widthMm, spread.widthLowMm, spread.widthHighMm, kMinWidthRangeMm),
            inRange(slant, spread.slantLow, spread.slantHigh, kMinSlantRange)};
}

double styleDistance(const StrokeStyle& a, const StrokeStyle& b, const StyleSpread& spread) {
    const auto u = styleCoordinates(a, spread), v = styleCoordinates(b, spread);
    return std::hypot(u[0] - v[0], u[1] - v[1], u[2] - v[2]);
}

}  // namespace calligraphy
