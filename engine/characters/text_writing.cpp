// SPDX-License-Identifier: Apache-2.0
#include "characters/text_writing.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>

#include "characters/character_sheet.h"
#include "characters/character_text.h"
#include "characters/stroke_types.h"
#include "core/atomic_file.h"
#include "core/csv_number.h"
#include "core/errors.h"
#include "core/parallel.h"
#include "io/color_image_file.h"

namespace calligraphy {

namespace {

constexpr std::size_t kFullSizeSheet = 200;

GrayImage shrink(const GrayImage& image, int factor) {
    if (factor == 1) {
        return image;
    }
    GrayImage result(image.width / factor, image.height / factor, 0.0f);
    const float weight = 1.0f / static_cast<float>(factor * factor);
    for (int y = 0; y < result.height * factor; ++y) {
        for (int x = 0; x < result.width * factor; ++x) {
            result.at(x / factor, y / factor) += weight * image.at(x, y);
        }
    }
    return result;
}

std::string inkColumns(const InkComparison& ink) {
    return formatCsvNumber(ink.iou) + "," + formatCsvNumber(ink.chamferUnits) + "," +
           std::to_string(ink.xorPixels);
}

std::string summaryColumns(const InkSummary& ink) {
    return std::to_string(ink.count) + "," + formatCsvNumber(ink.iou) + "," +
           formatCsvNumber(ink.chamferUnits) + "," + formatCsvNumber(ink.xorPixels);
}

void writeCsvFiles(const StrokeDataset& dataset, const TextJob& job, const TextJobResult& result) {
    std::ostringstream metrics, strokes, types, summary;
    metrics << "character,codepoint,strokes,iou,chamfer_units,xor_pixels,round_pen_iou,"
               "round_pen_chamfer_units,round_pen_xor_pixels\n";
    strokes << "character,codepoint,stroke,type,written_by,fit_residual,iou,chamfer_units,"
               "xor_pixels,quiz,blob\n";
    for (const CharacterMeasure& m : result.measures) {
        const std::string name = dataset.characters()[m.character].utf8();
        const std::string code = codepointLabel(m.codepoint);
        metrics << name << "," << code << "," << m.strokes.size() << "," << inkColumns(m.written)
                << "," << inkColumns(m.roundPen) << "\n";
        for (std::size_t s = 0; s < m.strokes.size(); ++s) {
            const StrokeMeasure& stroke = m.strokes[s];
            strokes << name << "," << code << "," << s + 1 << ","
                    << strokeTypeTable()[stroke.type].id << ","
                    << strokeClassInfo(stroke.writtenBy).id << ","
                    << formatCsvNumber(stroke.fitResidual) << "," << inkColumns(stroke.ink) << ","
                    << stroke.quizProblem << "," << (stroke.blob ? 1 : 0) << "\n";
        }
    }
    types << "type,hanzi,written_by,strokes,iou,chamfer_units,xor_pixels\n";
    for (const TypeSummary& t : result.types) {
        const StrokeTypeInfo& info = strokeTypeTable()[t.type];
        types << info.id << "," << info.hanzi << "," << strokeClassInfo(t.writtenBy).id << ","
              << summaryColumns(t.ink) << "\n";
    }
    summary << "what,count,iou,chamfer_units,xor_pixels\n"
            << "written," << summaryColumns(result.written) << "\n"
            << "round_pen," << summaryColumns(result.roundPen) << "\n"
            << "what,count,accepted\n";
    std::size_t strokeCount = 0;
    for (const CharacterMeasure& m : result.measures) {
        strokeCount += m.strokes.size();
    }
    summary << "quiz_strokes," << strokeCount << "," << formatCsvNumber(result.quizStrokesAccepted)
            << "\n"
            << "quiz_characters," << result.measures.size() << ","
            << formatCsvNumber(result.quizCharactersAccepted) << "\n"
            << "blob_strokes," << strokeCount << "," << result.blobStrokes << "\n";
    writeFileAtomically(job.out / "metrics.csv", metrics.str());
    writeFileAtomically(job.out / "strokes.csv", strokes.str());
    writeFileAtomically(job.out / "types.csv", types.str());
    writeFileAtomically(job.out / "summary.csv", summary.str());
}

}  // namespace

InkSummary summarise(const std::vector<InkComparison>& comparisons) {
    InkSummary summary;
    std::size_t withChamfer = 0;
    for (const InkComparison& c : comparisons) {
        ++summary.count;
        summary.iou += c.iou;
        summary.xorPixels += static_cast<double>(c.xorPixels);
        // −1 marks a comparison with one side empty: no distance to average.
        if (c.chamferUnits >= 0) {
            summary.chamferUnits += c.chamferUnits;
            ++withChamfer;
        }
    }
    if (summary.count > 0) {
        summary.iou /= static_cast<double>(summary.count);
        summary.xorPixels /= static_cast<double>(summary.count);
    }
    summary.chamferUnits =
        withChamfer > 0 ? summary.chamferUnits / static_cast<double>(withChamfer) : -1;
    return summary;
}

TextJobResult runTextJob(const StrokeDataset& dataset, const TextJob& job,
                         const TextProgress& progress) {
    const CharacterModels models = readCharacterModels(job.models);
    const WritingSetup setup = characterWritingSetup(job.boxMm);
    std::filesystem::create_directories(job.out);
    const std::size_t count = job.characters.size();
    const int factor =
        std::max(1, static_cast<int>(std::ceil(static_cast<double>(count) / kFullSizeSheet)));

    TextJobResult result;
    result.measures.resize(count);
    result.composed.resize(count);
    std::vector<GrayImage> sheetInk(count), sheetGlyph(count);
    std::mutex progressLock;
    std::size_t done = 0;
    parallelFor(count, [&](std::size_t i) {
        const RefinedCharacter* refined = nullptr;
        if (job.refinedElsewhere != nullptr) {
            const auto found = job.refinedElsewhere->find(job.characters[i]);
            refined = found != job.refinedElsewhere->end() ? &found->second : nullptr;
        }
        const EvaluatedCharacter evaluated =
            evaluateCharacter(dataset, job.characters[i], models, setup, job.composition,
                              job.pixels, job.refinement, job.writer, refined);
        if (job.characterImages) {
            writeColorPngFile(characterBesideGlyph(evaluated.written.ink, evaluated.glyph),
                              job.out / (codepointLabel(evaluated.measure.codepoint) + ".png"));
        }
        sheetInk[i] = shrink(evaluated.written.ink, factor);
        sheetGlyph[i] = shrink(evaluated.glyph, factor);
        result.measures[i] = evaluated.measure;
        result.composed[i] = evaluated.composed;
        if (progress) {
            const std::lock_guard<std::mutex> lock(progressLock);
            progress(++done, count);
        }
    });

    std::vector<const GrayImage*> inkCells, glyphCells;
    std::vector<InkComparison> written, roundPen;
    std::map<std::size_t, std::vector<InkComparison>> byType;
    std::map<std::size_t, StrokeClass> writerOfType;  // one run's models: one writer per type
    for (std::size_t i = 0; i < count; ++i) {
        inkCells.push_back(&sheetInk[i]);
        glyphCells.push_back(&sheetGlyph[i]);
        written.push_back(result.measures[i].written);
        roundPen.push_back(result.measures[i].roundPen);
        for (const StrokeMeasure& stroke : result.measures[i].strokes) {
            byType[stroke.type].push_back(stroke.ink);
            writerOfType[stroke.type] = stroke.writtenBy;
        }
    }
    result.written = summarise(written);
    result.roundPen = summarise(roundPen);
    std::size_t strokes = 0, strokesAccepted = 0, charactersAccepted = 0;
    for (const CharacterMeasure& m : result.measures) {
        for (const StrokeMeasure& stroke : m.strokes) {
            ++strokes;
            strokesAccepted += stroke.quizAccepted ? 1 : 0;
            result.blobStrokes += stroke.blob ? 1 : 0;
        }
        charactersAccepted += m.quizAccepted() ? 1 : 0;
    }
    result.quizStrokesAccepted =
        strokes > 0 ? static_cast<double>(strokesAccepted) / static_cast<double>(strokes) : 0.0;
    result.quizCharactersAccepted =
        count > 0 ? static_cast<double>(charactersAccepted) / static_cast<double>(count) : 0.0;
    for (const auto& [type, comparisons] : byType) {
        result.types.push_back({type, writerOfType[type], summarise(comparisons)});
    }
    writeColorPngFile(characterSheet(inkCells, glyphCells, job.columns), job.out / "sheet.png");
    writeCsvFiles(dataset, job, result);
    return result;
}

RefinedCharacters refineTextCharacters(const StrokeDataset& dataset, const TextJob& job,
                                       std::size_t first, std::size_t count) {
    if (!job.refinement.enabled) {
        throw std::invalid_argument("refineTextCharacters: the job's refinement is off");
    }
    if (first > job.characters.size() || count > job.characters.size() - first) {
        throw InputError("characters " + std::to_string(first) + "–" +
                         std::to_string(first + count) + " of a text of " +
                         std::to_string(job.characters.size()) + " were asked to be refined");
    }
    const CharacterModels models = readCharacterModels(job.models);
    const WritingSetup setup = characterWritingSetup(job.boxMm);
    std::vector<RefinedCharacter> refined(count);
    parallelFor(count, [&](std::size_t i) {
        refined[i] = refineComposedCharacter(dataset, job.characters[first + i], models, setup,
                                             job.composition, job.refinement);
    });
    RefinedCharacters result;
    for (std::size_t i = 0; i < count; ++i) {
        result.emplace(job.characters[first + i], std::move(refined[i]));
    }
    return result;
}

}  // namespace calligraphy
