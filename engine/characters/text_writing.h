// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "characters/character_evaluation.h"
#include "characters/refined_character.h"
#include "characters/stroke_refinement.h"

namespace calligraphy {

/// One writing of a list of characters, what `--batch write-text` and `character-benchmark` run.
struct TextJob {
    std::filesystem::path models;           ///< a run folder (readCharacterModels)
    std::filesystem::path out;              ///< created if missing
    std::vector<std::uint32_t> characters;  ///< dataset indices, in writing order
    CompositionSettings composition;
    RefinementSettings refinement;  ///< off unless refinement.enabled
    WriterKind writer = WriterKind::Kinematic;
    double boxMm = kDefaultCharacterBoxMm;
    int pixels = 256;             ///< per em square, for the images and the figures
    int columns = 10;             ///< of the sheet
    bool characterImages = true;  ///< write OUT/<U+XXXX>.png for each character
    /// Refinements another process made of some of the characters with this job's settings
    /// (refineTextCharacters): those are not refined again. Not owned; may be null.
    const RefinedCharacters* refinedElsewhere = nullptr;
};

/// The mean figures of a set of characters (or strokes).
struct InkSummary {
    std::size_t count = 0;
    double iou = 0, chamferUnits = 0, xorPixels = 0;
};
InkSummary summarise(const std::vector<InkComparison>& comparisons);

/// Per stroke type: how its strokes matched their outlines.
struct TypeSummary {
    std::size_t type = 0;
    StrokeClass writtenBy{};  ///< whose model wrote it: the type's own, or its stand-in class
    InkSummary ink;
};

struct TextJobResult {
    std::vector<CharacterMeasure> measures;   ///< per character, in the job's order
    std::vector<ComposedCharacter> composed;  ///< per character, as written (refined if asked)
    InkSummary written, roundPen;
    std::vector<TypeSummary> types;  ///< the types that occur, in the table's order
    /// The stroke-order quiz check (StrokeMeasure::quizAccepted): the share of strokes it
    /// accepts, and of characters all of whose strokes it accepts.
    double quizStrokesAccepted = 0, quizCharactersAccepted = 0;
    /// Strokes the blob check (StrokeMeasure::blob) took for blobs.
    std::size_t blobStrokes = 0;
};

/// Progress: (characters done, characters in all).
using TextProgress = std::function<void(std::size_t, std::size_t)>;

/// Writes every character and its figures into job.out:
///   <U+XXXX>.png   the written character beside its glyph (characterBesideGlyph; if asked)
///   sheet.png      all of them on 田字格 cells over their ghosted glyphs (characterSheet; cells
///                  shrunk by a whole factor beyond 200 characters, so the sheet stays a picture)
///   metrics.csv    character,codepoint,strokes,iou,chamfer_units,xor_pixels, then the same
///                  three for the round pen (round_pen.h)
///   strokes.csv    character,codepoint,stroke,type,written_by,fit_residual,iou,chamfer_units,
///                  xor_pixels,quiz,blob — each stroke against its own outline, the quiz
///                  check's verdict on its path ("none" when accepted, else the problem's id)
///                  and whether it is a blob (1) against its glyph (stroke_blob_check.h)
///   types.csv      type,hanzi,written_by,strokes,iou,chamfer_units,xor_pixels
///   summary.csv    what,count,iou,chamfer_units,xor_pixels for the written text and the round pen;
///                  then what,count,accepted for the quiz check of strokes and of characters,
///                  and blob_strokes,<strokes>,<blobs>
/// Files are written atomically. InputError for bad models, a box the arm cannot reach, a
/// character whose class has no model.
TextJobResult runTextJob(const StrokeDataset& dataset, const TextJob& job,
                         const TextProgress& progress = {});

/// The refinement search of job.characters[first, first + count) alone (job.refinement must be
/// enabled), what runTextJob would do for them, to hand it back as job.refinedElsewhere. Needs
/// only job.models; writes nothing. InputError as runTextJob.
RefinedCharacters refineTextCharacters(const StrokeDataset& dataset, const TextJob& job,
                                       std::size_t first, std::size_t count);

}  // namespace calligraphy
