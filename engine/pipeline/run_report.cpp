// SPDX-License-Identifier: Apache-2.0
#include "pipeline/run_report.h"

#include <cmath>
#include <cstdio>
#include <iomanip>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/image_grid.h"
#include "core/run_folder_layout.h"
#include "io/image_file.h"
#include "pipeline/report_characters.h"
#include "pipeline/report_html.h"
#include "plot/box_plot.h"
#include "plot/fitness_plot.h"
#include "plot/mean_path_plot.h"
#include "plot/width_profile_plot.h"

namespace calligraphy {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;
using report::escape;
using report::Figures;
using report::fixed;

namespace {

const StrokeClassInfo& info(const ClassRunResult& result) {
    return strokeClassInfo(result.stroke);
}

std::string id(const ClassRunResult& result) {
    return strokeClassId(result.stroke);
}

bool verified(const ClassRunResult& result) {
    return !result.scoresByGrade[0].empty() && !result.scoresByGrade[2].empty();
}

std::string duration(double seconds) {
    const long total = std::lround(seconds);
    std::ostringstream text;
    if (total >= 3600) {
        text << total / 3600 << " h " << std::setw(2) << std::setfill('0') << (total / 60) % 60
             << " min";
    } else if (total >= 60) {
        text << total / 60 << " min " << std::setw(2) << std::setfill('0') << total % 60 << " s";
    } else {
        text << fixed(seconds, 1) << " s";
    }
    return text.str();
}

// Stroke images for people: black ink on white paper unless the report asks for the scored
// polarity.
GrayImage forDisplay(GrayImage image, bool inkOnPaper) {
    if (inkOnPaper) {
        for (float& value : image.pixels) {
            value = 1.0f - value;
        }
    }
    return image;
}

GrayImage blankLike(const GrayImage& image) {
    return GrayImage(image.width, image.height, 0.0f);
}

BoxPlotPanel boxPanel(const ClassRunResult& result) {
    return {std::string(info(result).english) + "  (AUC " + fixed(result.aucGoodVsPoor, 3) + ")",
            {"Poor", "Acceptable", "Good"},
            {result.scoresByGrade[0], result.scoresByGrade[1], result.scoresByGrade[2]}};
}

FitnessCurvePanel fitnessPanel(const ClassRunResult& result) {
    FitnessCurvePanel panel;
    panel.title = id(result) + " - " + std::string(info(result).english);
    for (const DeLogLine& line : result.history) {
        panel.mean.push_back(line.mean);
        panel.min.push_back(line.min);
        panel.max.push_back(line.max);
        panel.best.push_back(line.best);
    }
    return panel;
}

// One row per style: its mean image, then its most typical samples (nearest the mean).
constexpr std::size_t kStyleSamples = 5;
GrayImage styleSheet(const ClassRunResult& result, bool inkOnPaper) {
    std::vector<GrayImage> cells;
    for (const StyleVariant& style : result.styles) {
        cells.push_back(style.centre);
        for (std::size_t k = 0; k < kStyleSamples; ++k) {
            cells.push_back(k < style.members.size() ? result.gallery[style.members[k]]
                                                     : blankLike(style.centre));
        }
    }
    return forDisplay(tileImages(cells, static_cast<int>(kStyleSamples + 1), 3, 3, 0.0f),
                      inkOnPaper);
}

// The learnt styles shown: the model and its variants, at most gallery.styles.
std::size_t learnedStylesShown(const RunResults& results, const ClassRunResult& result) {
    const std::size_t shown = std::min(result.learnedStyles.size(),
                                       static_cast<std::size_t>(results.config.gallery.styles));
    return shown >= 2 ? shown : 0;
}

// One row per learnt style: its first samples.
constexpr std::size_t kLearnedStyleColumns = 6;
GrayImage learnedStyleSheet(const ClassRunResult& result, std::size_t shown, bool inkOnPaper) {
    std::vector<GrayImage> cells;
    for (std::size_t s = 0; s < shown; ++s) {
        const std::vector<GrayImage>& samples = result.learnedStyles[s].samples;
        for (std::size_t k = 0; k < kLearnedStyleColumns; ++k) {
            cells.push_back(k < samples.size() ? samples[k] : blankLike(result.gallery.front()));
        }
    }
    return forDisplay(tileImages(cells, static_cast<int>(kLearnedStyleColumns), 3, 3, 0.0f),
                      inkOnPaper);
}

WidthProfilePanel widthPanel(const ClassRunResult& result) {
    const LearningQuality& q = result.quality;
    WidthProfilePanel panel;
    panel.title = id(result) + ": width along the stroke";
    for (int k = 0; k < kWidthStations; ++k) {
        const auto s = static_cast<std::size_t>(k);
        panel.fractions.push_back(widthStationFraction(k));
        panel.realLow.push_back(q.realWidthBand.low[s]);
        panel.realMedian.push_back(q.realWidthBand.median[s]);
        panel.realHigh.push_back(q.realWidthBand.high[s]);
        panel.learnt.push_back(q.galleryWidthMm[s]);
    }
    return panel;
}

void makeFigures(const RunResults& results, Figures& figures) {
    const bool ink = results.config.report.inkOnPaper;
    std::vector<BoxPlotPanel> boxes;
    std::vector<FitnessCurvePanel> curves;
    std::vector<GrayImage> allStages;
    for (const ClassRunResult& result : results.classes) {
        if (verified(result)) {
            boxes.push_back(boxPanel(result));
            figures.add(figureName(ClassFigure::Verification, id(result)),
                        renderBoxPlots({boxPanel(result)}, 1, id(result) + ": scores by grade"));
        }
        if (!result.history.empty()) {
            curves.push_back(fitnessPanel(result));
            figures.add(figureName(ClassFigure::Fitness, id(result)),
                        renderFitnessPlots({fitnessPanel(result)}, 1,
                                           id(result) + ": fitness per generation"));
        }
        if (!result.stages.empty()) {
            figures.add(figureName(ClassFigure::Stages, id(result)),
                        forDisplay(tileImages(result.stages, static_cast<int>(result.stages.size()),
                                              3, 3, 0.0f),
                                   ink));
            for (std::size_t k = 0; k < static_cast<std::size_t>(kLearningStages); ++k) {
                allStages.push_back(k < result.stages.size() ? result.stages[k]
                                                             : blankLike(result.stages.front()));
            }
        }
        if (!result.gallery.empty()) {
            figures.add(figureName(ClassFigure::Gallery, id(result)),
                        forDisplay(tileImages(result.gallery, 5, 3, 3, 0.0f), ink));
        }
        if (const std::size_t shown = learnedStylesShown(results, result); shown > 0) {
            figures.add(figureName(ClassFigure::Styles, id(result)),
                        learnedStyleSheet(result, shown, ink));
        } else if (!result.styles.empty()) {
            figures.add(figureName(ClassFigure::Styles, id(result)), styleSheet(result, ink));
        }
        if (result.quality.realWidthBand.measured && result.quality.widthAgreement >= 0) {
            figures.add(figureName(ClassFigure::WidthProfile, id(result)),
                        renderWidthProfilePlot(widthPanel(result)));
        }
        if (result.meanPath.points.size() >= 2) {
            figures.add(figureName(ClassFigure::MeanPath, id(result)),
                        renderMeanPathPlot(result.meanPath, id(result) + ": mean path"));
        }
        if (result.render) {
            figures.add(figureName(ClassFigure::Render, id(result)), readFileBytes(*result.render));
        }
    }
    if (!boxes.empty()) {
        figures.add(
            figureName(OverviewFigure::Verification),
            renderBoxPlots(boxes, 3, "Scores of graded test strokes (cf. the paper's Fig. 6)"));
    }
    if (!curves.empty()) {
        figures.add(
            figureName(OverviewFigure::Fitness),
            renderFitnessPlots(curves, 3, "Fitness per generation (cf. the paper's Fig. 8)"));
    }
    if (!allStages.empty()) {
        figures.add(figureName(OverviewFigure::Stages),
                    forDisplay(tileImages(allStages, kLearningStages, 3, 3, 0.0f), ink));
    }
}

const char* const kStyle = R"css(
body { margin: 0; background: #f6f1e7; color: #2a2622;
  font: 16px/1.55 "Noto Serif", "Noto Serif CJK SC", "Source Han Serif SC", "Songti SC", Georgia, serif; }
main { max-width: 1180px; margin: 0 auto; padding: 32px 40px 64px; background: #fffdf8;
  box-shadow: 0 0 24px rgba(60, 40, 20, 0.08); }
h1 { font-size: 30px; margin: 0 0 6px; letter-spacing: 0.02em; }
h1 .seal { display: inline-block; background: #b8322a; color: #fff; padding: 0 10px; margin-right: 12px;
  border-radius: 4px; font-weight: normal; }
h2 { font-size: 23px; border-bottom: 2px solid #b8322a; padding-bottom: 4px; margin-top: 44px; }
h3 { font-size: 20px; margin: 34px 0 8px; }
h3 .hanzi { font-size: 34px; margin-right: 10px; vertical-align: -4px; }
h3 .id { color: #8a8178; font: 14px monospace; margin-left: 8px; }
.lead { color: #5c544c; margin: 4px 0 18px; }
.facts { color: #5c544c; font-size: 14px; }
table { border-collapse: collapse; width: 100%; font-size: 14px; margin: 12px 0; }
th, td { padding: 5px 8px; border-bottom: 1px solid #e6ddd0; text-align: right; }
th { background: #f1e9dc; font-weight: 600; }
td.name, th.name { text-align: left; }
td.name .hanzi { font-size: 20px; margin-right: 6px; }
.miss { color: #b8322a; font-weight: 600; }
figure { margin: 14px 0 22px; }
figure img { max-width: 100%; border: 1px solid #e6ddd0; background: #fff; }
figure img.strokes { image-rendering: pixelated; }
figcaption { font-size: 14px; color: #5c544c; margin-top: 6px; max-width: 900px; }
.row { display: flex; flex-wrap: wrap; gap: 28px; align-items: flex-start; }
.row figure { flex: 0 1 auto; max-width: calc(50% - 14px); margin-right: 0; }
.row figcaption { max-width: none; }
figure.render img { max-width: 760px; }
.note { background: #f1e9dc; border-left: 4px solid #b8322a; padding: 8px 14px; font-size: 14px; }
footer { margin-top: 48px; font-size: 13px; color: #8a8178; }
code { font-size: 13px; }
)css";

// The brushwork columns: shape fidelity beside the round pen's, blob samples, and the width
// profile's agreement with the real band beside real strokes' own ("–" where not measured).
std::string brushworkCells(const LearningQuality& quality) {
    std::ostringstream html;
    if (quality.shapeFidelity < 0) {
        html << "<td>–</td><td>–</td>";
        return html.str();
    }
    html << "<td"
         << (quality.shapeFidelity < quality.roundPenFidelity || quality.blobSamples > 0
                 ? " class=\"miss\""
                 : "")
         << ">" << fixed(quality.shapeFidelity, 2) << " (" << fixed(quality.roundPenFidelity, 2)
         << "), " << quality.blobSamples << "</td><td"
         << (quality.widthAgreement < 0.5 * quality.realWidthAgreement ? " class=\"miss\"" : "")
         << ">" << fixed(quality.widthAgreement * 100, 0) << " % ("
         << fixed(quality.realWidthAgreement * 100, 0) << " %)</td>";
    return html.str();
}

std::string summaryTable(const RunResults& results) {
    std::ostringstream html;
    html << "<table><tr><th class=\"name\">stroke</th><th>evaluator AUC</th>"
            "<th>median score poor / acceptable / good</th><th>generations</th>"
            "<th>first mean</th><th>final mean fitness</th><th>best fitness</th>"
            "<th>learning time</th><th>recognised as the stroke (k-NN)</th>"
            "<th>mean path: direction, path / centre line</th>"
            "<th>true size: in range, mean length</th>"
            "<th>diversity (real strokes)</th>"
            "<th>shape fidelity (round pen), blobs</th>"
            "<th>width profile in the real band (real strokes)</th></tr>\n";
    for (const ClassRunResult& r : results.classes) {
        const bool learnt = !r.history.empty();
        html << "<tr><td class=\"name\"><span class=\"hanzi\">" << info(r).hanzi << "</span>"
             << escape(std::string(info(r).english)) << "</td><td"
             << (r.aucGoodVsPoor < 0.95 ? " class=\"miss\"" : "") << ">"
             << fixed(r.aucGoodVsPoor, 3) << "</td><td>" << fixed(r.medians[0], 2) << " / "
             << fixed(r.medians[1], 2) << " / " << fixed(r.medians[2], 2) << "</td>";
        if (learnt) {
            html << "<td>" << r.history.size() << "</td><td>" << fixed(r.history.front().mean, 3)
                 << "</td><td>" << fixed(r.history.back().mean, 3) << "</td><td>"
                 << fixed(r.bestFitness, 3) << "</td><td>" << duration(r.learningSeconds)
                 << "</td><td" << (r.quality.recognisedAsClass < 0.9 ? " class=\"miss\"" : "")
                 << ">" << fixed(r.quality.recognisedAsClass * 100, 0) << " %"
                 << (r.quality.knnRecognised >= 0
                         ? " (" + fixed(r.quality.knnRecognised * 100, 0) + " %)"
                         : std::string())
                 << "</td><td"
                 << (r.quality.meanPathDirection < 0.5 || r.quality.meanPathRetrace > 1.3
                         ? " class=\"miss\""
                         : "")
                 << ">" << fixed(r.quality.meanPathDirection * 100, 0) << " %, "
                 << fixed(r.quality.meanPathRetrace, 2) << "</td><td"
                 << (r.quality.extentInRange < 0.9 ? " class=\"miss\"" : "") << ">"
                 << fixed(r.quality.extentInRange * 100, 0) << " %, "
                 << fixed(r.quality.meanLengthMm, 0) << " mm</td><td"
                 << (r.quality.galleryPairwiseDifference < 0.5 * r.quality.realPairwiseDifference
                         ? " class=\"miss\""
                         : "")
                 << ">" << fixed(r.quality.galleryPairwiseDifference, 3) << " ("
                 << fixed(r.quality.realPairwiseDifference, 3) << ")</td>"
                 << brushworkCells(r.quality);
        } else if (!r.failure.empty()) {
            html << "<td colspan=\"11\" class=\"miss\">failed in " << escape(r.failure) << "</td>";
        } else {
            html << "<td colspan=\"11\">not learnt</td>";
        }
        html << "</tr>\n";
    }
    html << "</table>\n";
    return html.str();
}

// A class's figure, when the run drew it: the image, then its caption opened with the bold
// title; the caller writes the rest of the caption and kFigureEnd. False, writing nothing, when
// there is no such figure.
bool openFigure(std::ostream& html, const Figures& figures, ClassFigure figure,
                const std::string& name, const std::string& alt, const std::string& title,
                const std::string& cssClass = "") {
    const std::string file = figureName(figure, name);
    if (!figures.has(file)) {
        return false;
    }
    html << "<figure>" << figures.img(file, name + " " + alt, cssClass) << "<figcaption><b>"
         << title << "</b> ";
    return true;
}

constexpr const char* kFigureEnd = "</figcaption></figure>";

std::string classSection(const RunResults& results, const ClassRunResult& r,
                         const Figures& figures) {
    const std::string name = id(r);
    const std::string english(info(r).english);
    std::ostringstream html;
    html << "<h3 id=\"" << name << "\"><span class=\"hanzi\">" << info(r).hanzi << "</span>"
         << escape(english) << " <span class=\"facts\">" << info(r).pinyin
         << "</span><span class=\"id\">" << name << "</span></h3>\n";
    if (!r.history.empty()) {
        html << "<p class=\"facts\">Final mean fitness " << fixed(r.history.back().mean, 3)
             << " after " << r.history.size() << " generations (first generation "
             << fixed(r.history.front().mean, 3) << "); best model " << fixed(r.bestFitness, 3)
             << ", found in generation " << r.bestGeneration << "; learnt in "
             << duration(r.learningSeconds) << ". The stroke-type classifier recognises "
             << fixed(r.quality.recognisedAsClass * 100, 0) << " % of the gallery as "
             << info(r).hanzi;
        const std::string misreadings = describeMisreadings(r.quality, r.stroke);
        if (!misreadings.empty()) {
            html << " and reads the rest as: " << escape(misreadings);
        }
        html << ".</p>\n";
    }
    if (openFigure(html, figures, ClassFigure::Stages, name, "stages",
                   "Learning progress (cf. Fig. 7).", "strokes")) {
        html << "One stroke written by the best model found so far, at 15 moments spread evenly "
                "over the run, from left (the first generations) to right (the end)."
             << kFigureEnd << "\n";
    }
    html << "<div class=\"row\">";
    if (openFigure(html, figures, ClassFigure::Gallery, name, "gallery",
                   "Final gallery (cf. Fig. 10).", "strokes")) {
        html << r.gallery.size()
             << " strokes drawn from the final model and written by the robot, as a "
                "calligrapher repeats a stroke. Mean score "
             << fixed(r.quality.galleryMeanScore, 3) << "; recognised as " << info(r).hanzi << ": "
             << fixed(r.quality.recognisedAsClass * 100, 0) << " %; diversity "
             << fixed(r.quality.galleryPairwiseDifference, 3) << " (real strokes "
             << fixed(r.quality.realPairwiseDifference, 3) << ")." << kFigureEnd;
    }
    if (openFigure(html, figures, ClassFigure::MeanPath, name, "mean path",
                   "How the arm writes it.")) {
        html << "The best model's mean path: points numbered in writing order, from green to "
                "vermilion, arrows along the way, pale "
                "width growing with pressure. In the class's direction for "
             << fixed(r.quality.meanPathDirection * 100, 0)
             << " % of real strokes; path / ink centre line " << fixed(r.quality.meanPathRetrace, 2)
             << " (1 = the ink laid once, no scrubbing)." << kFigureEnd;
    }
    if (figures.has(figureName(ClassFigure::Styles, name))) {
        html << "<figure>"
             << figures.img(figureName(ClassFigure::Styles, name), name + " styles", "strokes");
        if (const std::size_t shown = learnedStylesShown(results, r); shown > 0) {
            html << "<figcaption><b>Style variants (cf. Fig. 11).</b> One row per style, each "
                    "its own trajectory model: the learnt model, then the variants the learner "
                    "chose (see the note at the end). Length and width at true scale, the chord's "
                    "heading; the images are the evaluator's, normalised in size. ";
            for (std::size_t s = 0; s < shown; ++s) {
                const LearnedStyle& style = r.learnedStyles[s];
                html << (s > 0 ? "; " : "") << (s + 1) << ": " << escape(describeStyle(style.style))
                     << ", fitness " << fixed(style.fitness, 3) << ", recognised "
                     << fixed(style.recognised * 100, 0) << " %";
            }
            html << ".</figcaption></figure>";
        } else {
            html << "<figcaption><b>Style variants (cf. Fig. 11).</b> ";
            if (!r.learnedStyles.empty()) {
                html << "The learner found no second style good enough (see the note at the "
                        "end), so, as in the paper, the gallery is split instead: ";
            } else {
                html << "The gallery split into ";
            }
            html << r.styles.size() << " styles by k-means on the images; each row starts with the "
                 << "style's average, then its most typical strokes. Sizes: ";
            for (std::size_t s = 0; s < r.styles.size(); ++s) {
                html << (s > 0 ? ", " : "") << r.styles[s].members.size();
            }
            html << " strokes.</figcaption></figure>";
        }
    }
    html << "</div>\n<div class=\"row\">";
    if (openFigure(html, figures, ClassFigure::WidthProfile, name, "width profile",
                   "Brushwork: the width along the stroke.")) {
        html << "The brush's width at sixteen places from the stroke's start to its end, the "
                "gallery's median "
                "(vermilion), against the class's real strokes at true scale: their 10–90 % band "
                "and median. The entry press, the body and the ending are where real strokes "
                "have them at "
             << fixed(r.quality.widthAgreement * 100, 0)
             << " % of the places (a real stroke: " << fixed(r.quality.realWidthAgreement * 100, 0)
             << " %). Shape fidelity " << fixed(r.quality.shapeFidelity, 2)
             << " against the round pen's " << fixed(r.quality.roundPenFidelity, 2) << "; "
             << r.quality.blobSamples << " blob(s) in the gallery." << kFigureEnd;
    }
    if (openFigure(html, figures, ClassFigure::Fitness, name, "fitness",
                   "Fitness per generation (cf. Fig. 8).")) {
        html << "How well the population's strokes score: the band spans the worst to the best "
                "model of each generation, the blue line is their mean, the red one the best "
                "found so far."
             << kFigureEnd;
    }
    if (!r.failure.empty()) {
        html << "<p class=\"note\">This stroke failed in " << escape(r.failure)
             << "; the other strokes went on.</p>\n";
    }
    if (openFigure(html, figures, ClassFigure::Verification, name, "verification",
                   "The judge of this stroke (cf. Fig. 6).")) {
        html << "Scores its evaluator gives to graded test strokes it never trained on; good "
                "strokes should score high, poor "
                "ones low. AUC "
             << fixed(r.aucGoodVsPoor, 3) << ", Spearman's ρ " << fixed(r.spearman, 2)
             << (r.meetsTarget ? ""
                               : " — <span class=\"miss\">misses the target (AUC ≥ 0.95, "
                                 "medians rising)</span>")
             << "." << kFigureEnd;
    }
    html << "</div>\n";
    if (figures.has(figureName(ClassFigure::Render, name))) {
        html << "<figure class=\"render\">"
             << figures.img(figureName(ClassFigure::Render, name), name + " render")
             << "<figcaption><b>The arm writing.</b> The simulated arm "
             << fixed(results.config.render.moment * 100, 0)
             << " % of the way through the best stroke, the ink so far on the board."
                "</figcaption></figure>\n";
    }
    return html.str();
}

std::string reportHtml(const RunResults& results, const Figures& figures) {
    const RunConfig& c = results.config;
    std::ostringstream html;
    html << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>"
         << escape(c.report.title) << "</title>\n<style>" << kStyle
         << "</style></head>\n<body><main>\n";
    html << "<h1><span class=\"seal\">书法</span>" << escape(c.report.title) << "</h1>\n";
    html << "<p class=\"lead\">A simulated robot arm learnt to write " << results.classes.size()
         << " basic strokes of Chinese calligraphy, after Gao et al. (2019): for each stroke an "
            "auto-encoder trained on real strokes judges how stroke-like a written image is, and "
            "differential evolution searches for a way of moving the brush whose strokes it "
            "judges well.</p>\n";
    html << "<p class=\"facts\">Settings: T = " << c.learning.points
         << " points per stroke, population Np = " << c.learning.population
         << (c.learning.islands > 1
                 ? " on each of " + std::to_string(c.learning.islands) +
                       " islands (migration every " + std::to_string(c.learning.migrationInterval) +
                       " generations)"
                 : std::string())
         << ", G = " << c.learning.generations << " generations, l = " << c.learning.samples
         << " samples per model, F = " << c.learning.F << ", Cr = " << c.learning.Cr << ", "
         << writerKindName(c.learning.writer) << " writer, seed " << c.seed
         << "; evaluators trained for at most " << c.evaluator.epochs << " epochs, scoring in "
         << results.scoringPrecision << ". Data: real strokes from "
         << escape(results.datasetProvenance)
         << " (outlines: Arphic Public License; stroke names: MIT). This session took "
         << duration(results.totalSeconds) << ".";
    if (!c.description.empty()) {
        html << " " << escape(c.description);
    }
    html << "</p>\n";

    html << "<h2>Summary</h2>\n" << summaryTable(results);
    html << "<p class=\"facts\">Evaluator AUC: how often a good test stroke outscores a poor one "
            "(1 = always). Fitness: what the learner maximised — with the class fitness each "
            "sample's evaluator score times the stroke-type classifier's probability of the "
            "class, its true size against real strokes and a pen path written once in the "
            "class's direction, and the samples' variety; with the paper's, the mean score of "
            "the strokes a model writes. Recognised: the share of the final gallery that the "
            "stroke-type classifier takes for this stroke (in brackets, the second opinion of a "
            "nearest-neighbour check over real strokes). Mean path: how many of the class's "
            "real strokes run in its direction, and its length over the ink's centre line "
            "(1 = the ink laid once). True size: the gallery samples within the 5–95 % length "
            "and aspect of real strokes at the 60 mm stroke box. Diversity: the mean difference "
            "between two gallery strokes, beside the same for real strokes.</p>\n";

    std::string failures;
    for (const ClassRunResult& r : results.classes) {
        if (!r.failure.empty()) {
            failures += "<li>" + escape(id(r) + ": " + r.failure) + "</li>";
        }
    }
    if (!failures.empty()) {
        html << "<p class=\"note\">Some strokes failed; the job went on with the others:</p><ul>"
             << failures << "</ul>\n";
    }
    html << "<h2>The judges: evaluators on graded strokes</h2>\n<figure>"
         << (figures.has(figureName(OverviewFigure::Verification))
                 ? figures.img(figureName(OverviewFigure::Verification),
                               "Box plots of scores by grade")
                 : std::string())
         << "<figcaption><b>Cf. the paper's Fig. 6.</b> For each stroke, the scores its "
            "evaluator gives to test strokes graded poor (distorted, broken, blobs, other "
            "strokes), acceptable (moderately warped, thickened or bent) and good (real strokes "
            "of characters it never saw). Boxes span the middle half, the bar is the median; a "
            "good judge puts the three boxes in rising order.</figcaption></figure>\n";

    if (figures.has(figureName(OverviewFigure::Fitness))) {
        html << "<h2>Learning</h2>\n<figure>"
             << figures.img(figureName(OverviewFigure::Fitness), "Fitness curves")
             << "<figcaption><b>Cf. the paper's Fig. 8.</b> Fitness per generation for every "
                "stroke: the band spans the population from worst to best, the blue line is "
                "its mean and the red line the best model found so far.</figcaption></figure>\n";
    }
    if (figures.has(figureName(OverviewFigure::Stages))) {
        html << "<figure>"
             << figures.img(figureName(OverviewFigure::Stages), "Learning stages", "strokes")
             << "<figcaption><b>Cf. the paper's Fig. 7.</b> One row per stroke (in the order of "
                "the table): the best model's stroke at 15 moments of learning, left to right."
                "</figcaption></figure>\n";
    }
    if (!results.renderNote.empty()) {
        html << "<p class=\"note\">" << escape(results.renderNote) << "</p>\n";
    }

    html << "<h2>Stroke by stroke</h2>\n";
    for (const ClassRunResult& r : results.classes) {
        html << classSection(results, r, figures);
    }
    html << report::charactersSection(results, figures);
    html << "<footer><p>How the figures were made. Graded strokes: good = real test strokes; "
            "acceptable = the same moderately warped, thickened or bent; poor = strongly "
            "distorted, truncated or broken strokes, blobs, scribbles and other classes' strokes "
            "(engine/evaluation/graded_strokes.h); "
         << c.verification.strokesPerGrade
         << " per grade. Styles: with the class fitness, the learnt model and up to "
         << c.gallery.styles - 1
         << " style variants (RUN/&lt;class&gt;/styles.json): every model differential "
            "evolution scored was offered to a MAP-Elites archive over length, width and slant, "
            "each cell keeping its fittest; at the end the elites of other styles were re-scored "
            "from "
         << kFinalSelectionSamples << " fresh samples, and a variant had to reach "
         << fixed(kStyleVariantQuality * 100, 0) << " % of the model's fitness, have "
         << fixed(kStyleVariantRecognised * 100, 0)
         << " % of its samples read as the class and at true size, and lie a third of the real "
            "strokes' range from the styles before it; otherwise k-means (k = "
         << c.gallery.styles
         << ") on the gallery's 28×28 pixels, started from the farthest points, so the split is "
            "the same for the same gallery. Stroke images are the 28×28 images the evaluator "
            "scores"
         << (c.report.inkOnPaper ? ", shown as black ink on white" : "") << ".</p>"
         << "<p>Every figure is also a PNG in <code>figures/</code>; the numbers are in "
            "<code>summary.json</code>; each stroke's run (history, gallery, model, checkpoint) "
            "is in <code>run/&lt;stroke&gt;/</code>. Evaluators: <code>"
         << escape(results.cacheFolder.string()) << "</code>.</p></footer>\n";
    html << "</main></body></html>\n";
    return html.str();
}

}  // namespace

std::string runSummaryJson(const RunResults& results) {
    Json classes = Json::array();
    Json failures = Json::array();
    for (const ClassRunResult& r : results.classes) {
        Json item{
            {"class", id(r)},
            {"hanzi", std::string(info(r).hanzi)},
            {"english", std::string(info(r).english)},
            {"evaluator",
             {{"from_cache", r.evaluatorFromCache},
              {"epochs", r.evaluatorEpochs},
              {"best_epoch", r.evaluatorBestEpoch},
              {"training_seconds", r.evaluatorTrainingSeconds},
              {"auc_good_vs_poor", r.aucGoodVsPoor},
              {"spearman", r.spearman},
              {"medians",
               {{"poor", r.medians[0]}, {"acceptable", r.medians[1]}, {"good", r.medians[2]}}},
              {"strokes_per_grade",
               {r.scoresByGrade[0].size(), r.scoresByGrade[1].size(), r.scoresByGrade[2].size()}},
              {"meets_target", r.meetsTarget}}}};
        if (!r.history.empty()) {
            Json styles = Json::array();
            for (const StyleVariant& style : r.styles) {
                styles.push_back(style.members.size());
            }
            item["learning"] = {{"generations", r.history.size()},
                                {"first_generation_mean", r.history.front().mean},
                                {"final_mean", r.history.back().mean},
                                {"final_min", r.history.back().min},
                                {"final_max", r.history.back().max},
                                {"best_fitness", r.bestFitness},
                                {"best_found_at_generation", r.bestGeneration},
                                {"seconds", r.learningSeconds}};
            item["gallery"] = {{"count", r.gallery.size()},
                               {"mean_score", r.quality.galleryMeanScore},
                               {"recognised_as_class", r.quality.recognisedAsClass},
                               {"mean_pairwise_difference", r.quality.galleryPairwiseDifference},
                               {"real_mean_pairwise_difference", r.quality.realPairwiseDifference},
                               {"style_sizes", styles}};
            Json learned = Json::array();
            for (const LearnedStyle& style : r.learnedStyles) {
                learned.push_back({{"length_mm", style.style.lengthMm},
                                   {"width_mm", style.style.widthMm},
                                   {"slant_deg", style.style.slant * 180 / 3.14159265358979323846},
                                   {"fitness", style.fitness},
                                   {"recognised_as_class", style.recognised}});
            }
            item["styles"] = learned;
            item["gallery"]["knn_recognised_as_class"] = r.quality.knnRecognised;
            item["gallery"]["true_scale_in_range"] = r.quality.extentInRange;
            item["gallery"]["mean_length_mm"] = r.quality.meanLengthMm;
            item["gallery"]["shape_fidelity"] = r.quality.shapeFidelity;
            item["gallery"]["round_pen_fidelity"] = r.quality.roundPenFidelity;
            item["gallery"]["blob_samples"] = r.quality.blobSamples;
            item["gallery"]["width_profile_agreement"] = r.quality.widthAgreement;
            item["gallery"]["real_width_profile_agreement"] = r.quality.realWidthAgreement;
            item["mean_path"] = {{"direction_agreement", r.quality.meanPathDirection},
                                 {"retrace", r.quality.meanPathRetrace}};
            const nlohmann::json readAs = r.quality.readAs;
            item["gallery"]["read_as"] = readAs;
        }
        item["render"] = r.render ? Json(r.render->filename().string()) : Json(nullptr);
        if (!r.failure.empty()) {
            item["failure"] = r.failure;
            failures.push_back(id(r) + ": " + r.failure);
        }
        classes.push_back(item);
    }
    char crc[16];
    std::snprintf(crc, sizeof crc, "%08x", static_cast<unsigned>(results.dataset.crc32));
    Json summary{
        {"format", "calligraphy-run-summary"},
        {"version", 1},
        {"title", results.config.report.title},
        {"config", Json::parse(runConfigJson(results.config))},
        {"dataset",
         {{"setting", results.dataset.setting},
          {"crc32", crc},
          {"size", results.dataset.size},
          {"provenance", results.datasetProvenance}}},
        {"evaluator_cache",
         {{"folder", results.cacheFolder.string()}, {"key", results.cacheKey.hash}}},
        {"session_seconds", results.totalSeconds},
        {"scoring_precision", results.scoringPrecision},
        {"renders", {{"available", results.renderNote.empty()}, {"note", results.renderNote}}},
        {"classes", classes},
        {"characters", report::charactersSummary(results)},
    };
    if (!results.characters.note.empty()) {
        summary["characters_note"] = results.characters.note;
    }
    if (!failures.empty()) {  // absent when every class finished, as in earlier reports
        summary["failures"] = failures;
    }
    return summary.dump(2) + "\n";
}

void writeRunReport(const RunResults& results, const fs::path& out) {
    const RunFolderLayout layout(out);
    Figures figures(layout.figures());
    makeFigures(results, figures);
    report::addCharacterFigures(results, figures);
    writeFileAtomically(layout.summary(), runSummaryJson(results));
    writeFileAtomically(layout.report(), reportHtml(results, figures));
}

}  // namespace calligraphy
