// SPDX-License-Identifier: Apache-2.0
#include "calibration/line_width_measurement.h"

#include <algorithm>
#include <cmath>
#include <optional>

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

namespace {

// The rectified photo across the sheet: one brightness per row over the lines' middle (30–70 %
// of their length) from the top of the first line's band to the bottom of the last's, the
// paper's brightness (the bare margins beside the lines, over the same rows) and the ink's
// (the darkest of those rows).
struct SheetScan {
    int top = 0;                  ///< the rectified row of profile[0]
    std::vector<double> profile;  ///< rows top … bottom
    double paper = 0, ink = 0;
    /// The dark runs down the sheet (ink coverage ≥ kRunCoverage, gaps under a millimetre
    /// closed): first and last row of each, in rectified rows.
    std::vector<std::pair<int, int>> runs;
};

constexpr double kRunCoverage = 0.3;

class SheetGeometry {
  public:
    SheetGeometry(const Board& board, const CalibrationSheet& sheet, const GrayImage& image)
        : board_(board), sheet_(sheet), image_(image) {}
    // Rectified pixel ↔ board mm (rectifyPhoto's convention).
    int column(double x) const {
        return std::clamp(static_cast<int>(std::floor((x - kInsetMm) * kRectifiedPixelsPerMm)), 0,
                          image_.width - 1);
    }
    int row(double y) const {
        return std::clamp(
            static_cast<int>(std::floor((board_.height - kInsetMm - y) * kRectifiedPixelsPerMm)), 0,
            image_.height - 1);
    }
    int bandTop(std::size_t i) const { return row(sheet_.lineY[i] + sheet_.pitch / 2); }
    int bandBottom(std::size_t i) const { return row(sheet_.lineY[i] - sheet_.pitch / 2); }

  private:
    const Board& board_;
    const CalibrationSheet& sheet_;
    const GrayImage& image_;
};

SheetScan scanSheet(const GrayImage& image, const Board& board, const CalibrationSheet& sheet) {
    const SheetGeometry at(board, sheet, image);
    SheetScan scan;
    scan.top = at.bandTop(0);
    const int bottom = at.bandBottom(sheet.lineY.size() - 1);
    std::vector<double> paperPixels;
    for (int r = scan.top; r <= bottom; ++r) {
        for (int c = at.column(kInsetMm + 2); c <= at.column(sheet.left - 5); ++c) {
            paperPixels.push_back(image.at(c, r));
        }
        for (int c = at.column(sheet.right + 5); c <= at.column(board.width - kInsetMm - 2); ++c) {
            paperPixels.push_back(image.at(c, r));
        }
    }
    scan.paper = median(paperPixels);
    const double length = sheet.right - sheet.left;
    const int c0 = at.column(sheet.left + 0.3 * length), c1 = at.column(sheet.left + 0.7 * length);
    scan.ink = scan.paper;
    for (int r = scan.top; r <= bottom; ++r) {
        double sum = 0;
        for (int c = c0; c <= c1; ++c) {
            sum += image.at(c, r);
        }
        scan.profile.push_back(sum / (c1 - c0 + 1));
        scan.ink = std::min(scan.ink, scan.profile.back());
    }
    const int gap = static_cast<int>(kRectifiedPixelsPerMm);  // a millimetre
    for (std::size_t i = 0; i < scan.profile.size(); ++i) {
        const double coverage = (scan.paper - scan.profile[i]) / (scan.paper - scan.ink);
        if (!(coverage >= kRunCoverage)) {
            continue;
        }
        const int r = scan.top + static_cast<int>(i);
        if (!scan.runs.empty() && r - scan.runs.back().second <= gap) {
            scan.runs.back().second = r;
        } else {
            scan.runs.push_back({r, r});
        }
    }
    return scan;
}

bool hasContrast(const SheetScan& scan) {
    return scan.paper - scan.ink > 0.1;
}

// One dark run per line, each centred within a quarter pitch of its line: the sheet as written.
bool linesWhereTheSheetPutsThem(const SheetScan& scan, const GrayImage& image, const Board& board,
                                const CalibrationSheet& sheet) {
    if (!hasContrast(scan) || scan.runs.size() != sheet.lineY.size()) {
        return false;
    }
    const SheetGeometry at(board, sheet, image);
    const double quarter = sheet.pitch / 4 * kRectifiedPixelsPerMm;
    for (std::size_t i = 0; i < scan.runs.size(); ++i) {
        const double centre = (scan.runs[i].first + scan.runs[i].second) / 2.0;
        if (std::abs(centre - at.row(sheet.lineY[i])) > quarter) {
            return false;
        }
    }
    return true;
}

// A run that covers two lines' places: lines so wide they merged (said per line, below).
bool linesMerged(const SheetScan& scan, const GrayImage& image, const Board& board,
                 const CalibrationSheet& sheet) {
    const SheetGeometry at(board, sheet, image);
    for (const auto& [first, last] : scan.runs) {
        int covered = 0;
        for (const double y : sheet.lineY) {
            covered += at.row(y) >= first && at.row(y) <= last ? 1 : 0;
        }
        if (covered > 1) {
            return true;
        }
    }
    return false;
}

// Widths that fall as the depths deepen, for every pair: the brush cannot do that, a sheet
// turned round on the board (or depths given in the other order) can.
bool thinnerWhenDeeper(const std::vector<LineWidth>& widths) {
    if (widths.size() < 3) {
        return false;
    }
    for (std::size_t i = 0; i < widths.size(); ++i) {
        for (std::size_t j = 0; j < widths.size(); ++j) {
            if (widths[i].depth < widths[j].depth && !(widths[i].width > widths[j].width)) {
                return false;
            }
        }
    }
    return true;
}

}  // namespace

std::vector<LineWidth> measureLineWidths(const Camera& camera, const Board& board,
                                         const GrayImage& photo, const CalibrationSheet& sheet) {
    const double ppm = kRectifiedPixelsPerMm;
    const GrayImage image = rectifyPhoto(camera, board, photo, ppm, kInsetMm);
    const SheetGeometry at(board, sheet, image);
    const SheetScan scan = scanSheet(image, board, sheet);
    const double paper = scan.paper, ink = scan.ink;
    if (!hasContrast(scan)) {
        throw InputError(
            "calibration photo: no ink lines found (paper and ink differ by less than 10 % of "
            "full scale); is it a photo of the test sheet from the studio's camera?");
    }
    // Another number of lines than the depths asked for is another sheet (lines so wide that
    // they merge are said per line, below).
    if (!linesWhereTheSheetPutsThem(scan, image, board, sheet) &&
        !linesMerged(scan, image, board, sheet) && scan.runs.size() != sheet.depths.size()) {
        throw InputError("calibration photo: " + std::to_string(scan.runs.size()) +
                         " ink line(s) found across the sheet, but --depths names " +
                         std::to_string(sheet.depths.size()) +
                         "; were the same --depths written? (give `calibrate measure` the "
                         "--depths `calibrate sheet` wrote)");
    }

    // Each line's band, averaged along its middle: one brightness per row.
    std::vector<std::vector<double>> profiles;
    for (std::size_t i = 0; i < sheet.depths.size(); ++i) {
        const auto first = scan.profile.begin() + (at.bandTop(i) - scan.top);
        profiles.emplace_back(first, first + (at.bandBottom(i) - at.bandTop(i)));
    }
    // Every line is measured before any is judged: a photo turned upside down shows its lines
    // in their places, the deepest first, and its edge lines blur into the bands' edges.
    std::vector<LineWidth> widths;
    std::optional<std::string> problem;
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
        widths.push_back({sheet.depths[i], width});
        if (problem) {
            continue;
        }
        if (width < kMinimumWidthMm) {
            problem = line + " is missing (" + formatFixed(width, 3) +
                      " mm of ink across it); were the same --depths written?";
            continue;
        }
        // Where the ink's centre lies, from the band's centre (mm; the rows run down the page).
        const double offset = (moment / coverage + 0.5) / ppm - sheet.pitch / 2;
        if (std::abs(offset) > sheet.pitch / 4) {
            problem = line + " is not where the sheet puts it (its ink is centred " +
                      formatFixed(-offset, 1) +
                      " mm from its place); were the same --depths written?";
            continue;
        }
        const double edge =
            std::max(paper - profile.front(), paper - profile.back()) / (paper - ink);
        if (edge > 0.25) {
            problem = line + " reaches into its neighbour's band (the lines are " +
                      formatFixed(sheet.pitch, 1) +
                      " mm apart): this brush needs fewer or shallower --depths";
        }
    }
    if (thinnerWhenDeeper(widths)) {
        throw InputError(
            "calibration photo: the photo looks upside down (turned by 180°): its lines grow "
            "thinner as --depths deepen (" +
            formatFixed(widths.front().width, 2) + " mm at " +
            formatFixed(widths.front().depth, 2) + " mm, " + formatFixed(widths.back().width, 2) +
            " mm at " + formatFixed(widths.back().depth, 2) +
            " mm), which no brush does; turn the photo (or the sheet on the board) round, or "
            "give the --depths in the order they were written");
    }
    if (problem) {
        throw InputError(*problem);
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
