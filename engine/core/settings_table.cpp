// SPDX-License-Identifier: Apache-2.0
#include "core/settings_table.h"

namespace calligraphy::settings {

const std::vector<const Setting*>& allSettings() {
    static const std::vector<const Setting*> all{
        &kSeed,
        &kEvaluatorEpochs,
        &kEvaluatorBatch,
        &kEvaluatorPatience,
        &kEvaluatorLearningRate,
        &kEvaluatorValidationFraction,
        &kClassifierEpochs,
        &kClassifierPerType,
        &kClassifierFakes,
        &kVerificationStrokesPerGrade,
        &kVerificationSeed,
        &kPoints,
        &kPopulation,
        &kGenerations,
        &kSamples,
        &kF,
        &kCr,
        &kWriter,
        &kOrder,
        &kFitness,
        &kIslands,
        &kMigrationInterval,
        &kCheckpointEvery,
        &kGalleryCount,
        &kGalleryStyles,
        &kRenderEnabled,
        &kRenderWidth,
        &kRenderHeight,
        &kRenderMoment,
        &kCharactersEnabled,
        &kCharactersRefine,
        &kReportInkOnPaper,
        &kPracticeMissesBeforeHint,
    };
    return all;
}

std::string markdownRows() {
    std::string rows;
    for (const Setting* s : allSettings()) {
        std::string meaning(s->help);
        if (!s->symbol.empty()) {
            meaning = std::string(s->symbol) + ", " + meaning;
        }
        if (!s->flag.empty()) {
            meaning += " (`" + std::string(s->flag) + "`)";
        }
        std::string range;  // a choice's bars would end the Markdown cell
        for (const char c : s->rangeText()) {
            range += c == '|' ? std::string("\\|") : std::string(1, c);
        }
        rows += "| `" + std::string(s->key) + "` | " + range + " | " + s->defaultText() + " | " +
                meaning + " |\n";
    }
    return rows;
}

}  // namespace calligraphy::settings
