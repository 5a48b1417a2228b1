// SPDX-License-Identifier: Apache-2.0
#include "calibration/line_width_measurement.h"

#include <algorithm>
#include <cmath>

#include "core/csv_number.h"
#include "core/errors.h"

namespace calligraphy {

namespace {

constexpr double kRectifiedPixelsPerMm = 8;
constexpr double kInsetMm = 3;
constexpr double kMinimumWidthMm = 0.2;

double median(std::vector<double> values) {
    if (values.empty()) {
        return 0;
    }
    const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
    std::nth_element(values.begin(), middle, values.end());
    return *middle;
}

}  // namespace

std::vector<LineWidth> measureLineWidths(const Camera& camera, const Board& board,
                                         const GrayImage& photo, const CalibrationSheet& sheet) {
    const double ppm = kRectifiedPixelsPerMm;
    const GrayImage image = rectifyPhoto(camera, board, photo, ppm, kInsetMm);
    // Rectified pixel ↔ board mm (rectifyPhoto's convention).
    auto column = [&](double x) {
        return std::clamp(static_cast<int>(std::floor((x - kInsetMm) * ppm)), 0, image.width - 1);
    };
    auto row = [&](double y) {
        return std::clamp(static_cast<int>(std::floor((board.height - kInsetMm - y) * ppm)), 0,
                          image.height - 1);
    };

    // Paper: the bare margins beside the lines, over the lines' height.
    std::vector<double> paperPixels;
    const int top = row(sheet.lineY.front() + sheet.pitch / 2);
    const int bottom = row(sheet.lineY.back() - sheet.pitch / 2);
    for (int r = top; r <= bottom; ++r) {
        for (int c = column(kInsetMm + 2); c <= column(sheet.left - 5); ++c) {
            paperPixels.push_back(image.at(c, r));
        }
        for (int c = column(sheet.right + 5); c <= column(board.width - kInsetMm - 2); ++c) {
            paperPixels.push_back(image.at(c, r));
        }
    }
    const double paper = median(paperPixels);

    // Each line's band, averaged along its middle: one brightness per row.
    const double length = sheet.right - sheet.left;
    const int c0 = column(sheet.left + 0.3 * length), c1 = column(sheet.left + 0.7 * length);
    std::vector<std::vector<double>> profiles;
    double ink = paper;
    for (std::size_t i = 0; i < sheet.depths.size(); ++i) {
        const int r0 = row(sheet.lineY[i] + sheet.pitch / 2);
        const int r1 = row(sheet.lineY[i] - sheet.pitch / 2);
        std::vector<double> profile;
        for (int r = r0; r < r1; ++r) {
            double sum = 0;
            for (int c = c0; c <= c1; ++c) {
                sum += image.at(c, r);
            }
            profile.push_back(sum / (c1 - c0 + 1));
            ink = std::min(ink, profile.back());
        }
        profiles.push_back(std::move(profile));
    }
    if (!(paper - ink > 0.1)) {
        throw InputError(
            "calibration photo: no ink lines found (paper and ink differ by less than 10 % of "
            "full scale); is it a photo of the test sheet from the studio's camera?");
    }
    std::vector<LineWidth> widths;
    for (std::size_t i = 0; i < profiles.size(); ++i) {
        const std::string line =
            "calibration photo: the test line at depth " + formatFixed(sheet.depths[i], 2) + " mm";
        const std::vector<double>& profile = profiles[i];
        double coverage = 0, moment = 0;
        for (std::size_t r = 0; r < profile.size(); ++r) {
            const double c = (paper - profile[r]) / (paper - ink);
            coverage += c;
            moment += c * static_cast<double>(r);
        }
        const double width = coverage / ppm;
        if (width < kMinimumWidthMm) {
            throw InputError(line + " is missing (" + formatFixed(width, 3) +
                             " mm of ink across it); were the same --depths written?");
        }
        // Where the ink's centre lies, from the band's centre (mm; the rows run down the page).
        const double offset = (moment / coverage + 0.5) / ppm - sheet.pitch / 2;
        if (std::abs(offset) > sheet.pitch / 4) {
            throw InputError(line + " is not where the sheet puts it (its ink is centred " +
                             formatFixed(-offset, 1) +
                             " mm from its place); were the same --depths written?");
        }
        const double edge =
            std::max(paper - profile.front(), paper - profile.back()) / (paper - ink);
        if (edge > 0.25) {
            throw InputError(line + " reaches into its neighbour's band (the lines are " +
                             formatFixed(sheet.pitch, 1) +
                             " mm apart): this brush needs fewer or shallower --depths");
        }
        widths.push_back({sheet.depths[i], width});
    }
    return widths;
}

BrushProfile fitBrushProfile(const std::vector<LineWidth>& widths) {
    if (widths.size() < 2) {
        throw InputError("brush fit: at least two measured lines are needed");
    }
    // ln(w/2) = ln k + e·ln δ.
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (const LineWidth& w : widths) {
        if (!(w.depth > 0) || !(w.width > 0)) {
            throw InputError("brush fit: depths and widths must be positive");
        }
        const double x = std::log(w.depth), y = std::log(w.width / 2);
        sx += x;
        sy += y;
        sxx += x * x;
        sxy += x * y;
    }
    const double n = static_cast<double>(widths.size());
    const double spread = sxx - sx * sx / n;
    if (!(spread > 1e-12)) {
        throw InputError("brush fit: the lines need at least two different depths");
    }
    BrushProfile profile;
    profile.radiusExponent = (sxy - sx * sy / n) / spread;
    profile.radiusGain = std::exp((sy - profile.radiusExponent * sx) / n);
    return profile;
}

double profileRmsError(const BrushProfile& profile, const std::vector<LineWidth>& widths) {
    double sum = 0;
    for (const LineWidth& w : widths) {
        const double fitted = 2 * profile.radiusGain * std::pow(w.depth, profile.radiusExponent);
        sum += (fitted - w.width) * (fitted - w.width);
    }
    return widths.empty() ? 0 : std::sqrt(sum / static_cast<double>(widths.size()));
}

}  // namespace calligraphy
