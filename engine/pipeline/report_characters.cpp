// SPDX-License-Identifier: Apache-2.0
#include "pipeline/report_characters.h"

#include <sstream>

#include "characters/stroke_types.h"
#include "core/atomic_file.h"

namespace calligraphy::report {

namespace {

using Json = nlohmann::ordered_json;

std::string inkCells(const InkSummary& ink) {
    return "<td>" + std::to_string(ink.count) + "</td><td>" + fixed(ink.iou, 3) + "</td><td>" +
           (ink.chamferUnits >= 0 ? fixed(ink.chamferUnits, 1) : std::string("–")) + "</td><td>" +
           fixed(ink.xorPixels, 0) + "</td>";
}

Json inkJson(const InkSummary& ink) {
    return {{"count", ink.count},
            {"iou", ink.iou},
            {"chamfer_units", ink.chamferUnits},
            {"xor_pixels", ink.xorPixels}};
}

// The sheet runTextJob wrote into `folder`, as a figure of the report.
void addSheet(Figures& figures, const std::string& name, const std::filesystem::path& folder) {
    const std::filesystem::path sheet = folder / "sheet.png";
    if (std::filesystem::exists(sheet)) {
        figures.add(name, readFileBytes(sheet));
    }
}

bool written(const CharactersRunResult& c) {
    return c.showcasePlaced && c.showcaseRefined && c.benchmark;
}

std::string typeTable(const TextJobResult& benchmark) {
    std::ostringstream html;
    html << "<table><tr><th class=\"name\">stroke type</th><th>written by</th><th>strokes</th>"
            "<th>IoU with its outline</th></tr>\n";
    for (const TypeSummary& type : benchmark.types) {
        const StrokeTypeInfo& info = strokeTypeTable()[type.type];
        html << "<tr><td class=\"name\"><span class=\"hanzi\">" << info.hanzi << "</span>"
             << escape(std::string(info.english)) << "</td><td>"
             << (static_cast<std::size_t>(type.writtenBy) == type.type
                     ? std::string("its own model")
                     : std::string(strokeClassInfo(type.writtenBy).hanzi))
             << "</td><td>" << type.ink.count << "</td><td"
             << (type.ink.iou < 0.5 ? " class=\"miss\"" : "") << ">" << fixed(type.ink.iou, 2)
             << "</td></tr>\n";
    }
    html << "</table>\n";
    return html.str();
}

}  // namespace

void addCharacterFigures(const RunResults& results, Figures& figures) {
    const CharactersRunResult& c = results.characters;
    if (written(c)) {
        addSheet(figures, "characters_showcase_placed.png", c.folder / "showcase-placed");
        addSheet(figures, "characters_showcase_refined.png", c.folder / "showcase-refined");
        addSheet(figures, "characters_benchmark.png", c.folder / "benchmark");
    }
}

std::string charactersSection(const RunResults& results, const Figures& figures) {
    const CharactersRunResult& c = results.characters;
    std::ostringstream html;
    html << "<h2>Whole characters</h2>\n";
    if (!written(c)) {
        html << "<p class=\"note\">" << escape(c.note.empty() ? "No whole characters." : c.note)
             << "</p>\n";
        return html.str();
    }
    html << "<p class=\"lead\">The paper's future work: every stroke of a character, in the "
            "font's stroke order, is its stroke type's learnt model placed onto the character's "
            "stroke (a similarity fitted to the stroke's centre line, the pressure from the "
            "outline's width), and the arm writes the character stroke after stroke, lifting "
            "the brush between them. Placed, a character is written with the learnt strokes "
            "themselves; refined, each placed stroke was then bent towards the font's own "
            "stroke by differential evolution over its points and pressures (IoU with the "
            "stroke's outline). Each cell shows the written ink over the font's glyph in grey."
            "</p>\n";
    if (figures.has("characters_showcase_placed.png") &&
        figures.has("characters_showcase_refined.png")) {
        html << "<figure>"
             << figures.img("characters_showcase_placed.png", "The showcase text, placed",
                            "strokes")
             << figures.img("characters_showcase_refined.png", "The showcase text, refined",
                            "strokes")
             << "<figcaption><b>" << escape(results.config.characters.text)
             << "</b> (the opening of Wang Xizhi's 兰亭集序 by default) — top: the learnt "
                "models placed; bottom: refined against the glyph.</figcaption></figure>\n";
    }
    html << "<table><tr><th class=\"name\">written</th><th>characters</th><th>IoU with the "
            "glyph</th><th>Chamfer (font units)</th><th>XOR (px)</th></tr>\n"
         << "<tr><td class=\"name\">showcase, placed</td>" << inkCells(c.showcasePlaced->written)
         << "</tr>\n<tr><td class=\"name\">showcase, refined</td>"
         << inkCells(c.showcaseRefined->written)
         << "</tr>\n<tr><td class=\"name\">showcase, round pen along the medians</td>"
         << inkCells(c.showcasePlaced->roundPen) << "</tr>\n<tr><td class=\"name\">benchmark set, "
         << (c.benchmarkRefined ? "refined" : "placed") << "</td>" << inkCells(c.benchmark->written)
         << "</tr>\n<tr><td class=\"name\">benchmark set, round pen along the medians</td>"
         << inkCells(c.benchmark->roundPen) << "</tr>\n</table>\n";
    html << "<p class=\"facts\">IoU: the written ink and the glyph's filled outlines, both at "
            "256 px per em square and thresholded at half coverage, overlap over union. Chamfer: "
            "the mean distance from each ink pixel to the other's nearest, both ways (1024 font "
            "units to the em). The round pen draws each median with one width per character, "
            "the font's own stroke weight: a yardstick of what a plain pen along the right "
            "centre lines reaches. The benchmark set: 永, the 100 test-split characters with the "
            "most strokes and 100 other test-split characters (seeded).</p>\n";
    if (figures.has("characters_benchmark.png")) {
        html << "<figure>"
             << figures.img("characters_benchmark.png", "The benchmark set", "strokes")
             << "<figcaption><b>The benchmark set, " << (c.benchmarkRefined ? "refined" : "placed")
             << ".</b> " << c.benchmark->measures.size()
             << " characters; metrics.csv, strokes.csv and types.csv in <code>characters/"
                "benchmark/</code>.</figcaption></figure>\n";
    }
    html << "<p>Per stroke type (benchmark set): each stroke's ink against its own outline. "
            "Types without a model of their own are written by the class whose real strokes "
            "they resemble most.</p>\n"
         << typeTable(*c.benchmark);
    return html.str();
}

Json charactersSummary(const RunResults& results) {
    const CharactersRunResult& c = results.characters;
    if (!written(c)) {
        return nullptr;
    }
    return {{"text", results.config.characters.text},
            {"showcase",
             {{"placed", inkJson(c.showcasePlaced->written)},
              {"refined", inkJson(c.showcaseRefined->written)},
              {"round_pen", inkJson(c.showcasePlaced->roundPen)}}},
            {"benchmark",
             {{"refined", c.benchmarkRefined},
              {"written", inkJson(c.benchmark->written)},
              {"round_pen", inkJson(c.benchmark->roundPen)}}},
            {"folder", c.folder.string()}};
}

}  // namespace calligraphy::report
