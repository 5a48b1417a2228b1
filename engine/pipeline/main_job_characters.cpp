// SPDX-License-Identifier: Apache-2.0
// Step 7 of the main job (docs/main-job.md): whole characters from the learnt models — the showcase
// text placed and refined, and the benchmark set — written by the kinematic arm into
// DIR/characters/ and measured against the font's glyphs.

#include <algorithm>

#include "characters/benchmark_set.h"
#include "core/errors.h"
#include "core/run_folder_layout.h"
#include "pipeline/main_job_steps.h"

namespace calligraphy {

namespace fs = std::filesystem;

namespace {

// The classes of the nine this run has no finished model of ("" when it has all).
std::string missingClasses(const RunResults& results) {
    std::string missing;
    for (const StrokeClassInfo& info : strokeClassTable()) {
        const auto found = std::find_if(
            results.classes.begin(), results.classes.end(),
            [&](const ClassRunResult& r) { return r.stroke == info.stroke && r.failure.empty(); });
        if (found == results.classes.end()) {
            missing += (missing.empty() ? "" : ", ") + std::string(info.hanzi);
        }
    }
    return missing;
}

}  // namespace

const char* characterTextFolder(CharacterText text) {
    switch (text) {
        case CharacterText::ShowcasePlaced:
            return "showcase-placed";
        case CharacterText::ShowcaseRefined:
            return "showcase-refined";
        case CharacterText::Benchmark:
            return "benchmark";
    }
    return "?";
}

TextJob characterTextJob(const MainJobContext& job, CharacterText text) {
    const CharactersRunResult& characters = job.results.characters;
    TextJob textJob;
    const RunFolderLayout layout(job.options.out);
    textJob.models = layout.learnFolders();
    textJob.out = layout.characters() / characterTextFolder(text);
    textJob.composition.seed = job.config.seed;
    textJob.refinement.seed = job.config.seed;
    if (text == CharacterText::Benchmark) {
        textJob.characters = characterBenchmarkSet(*job.dataset);
        textJob.columns = 10;
        textJob.characterImages = false;
        textJob.refinement.enabled = job.config.characters.refine;
    } else {
        textJob.characters = characters.showcase;
        textJob.columns = static_cast<int>(std::min<std::size_t>(10, characters.showcase.size()));
        textJob.refinement.enabled = text == CharacterText::ShowcaseRefined;
    }
    const auto found = job.options.charactersRefinedElsewhere.find(text);
    if (found != job.options.charactersRefinedElsewhere.end()) {
        textJob.refinedElsewhere = &found->second;
    }
    return textJob;
}

void writeCharactersStep(MainJobContext& job) {
    const CharactersConfig& config = job.config.characters;
    CharactersRunResult& characters = job.results.characters;
    if (!config.enabled) {
        job.progress.beginStep(7, kMainJobSteps, "characters", "off (characters.enabled is false)",
                               0);
        characters.note = "Whole characters were switched off (characters.enabled).";
        return;
    }
    const std::string missing = missingClasses(job.results);
    if (!missing.empty()) {
        job.progress.beginStep(7, kMainJobSteps, "characters", "none: a class has no model", 0);
        characters.note =
            "No whole characters: a character needs a learnt model of each of the "
            "nine classes, and this run has none of " +
            missing + ".";
        return;
    }
    characters.folder = RunFolderLayout(job.options.out).characters();
    const TextJob benchmark = characterTextJob(job, CharacterText::Benchmark);
    job.progress.beginStep(7, kMainJobSteps, "characters",
                           config.text + " placed and refined, " +
                               std::to_string(benchmark.characters.size()) +
                               " benchmark characters" + (config.refine ? " refined" : "") + " → " +
                               characters.folder.string(),
                           3);
    try {
        characters.showcasePlaced =
            runTextJob(*job.dataset, characterTextJob(job, CharacterText::ShowcasePlaced));
        job.progress.update(
            1, "showcase placed: IoU " + fixedDigits(characters.showcasePlaced->written.iou, 3));
        characters.showcaseRefined =
            runTextJob(*job.dataset, characterTextJob(job, CharacterText::ShowcaseRefined));
        job.progress.update(
            2, "showcase refined: IoU " + fixedDigits(characters.showcaseRefined->written.iou, 3));
        characters.benchmark = runTextJob(*job.dataset, benchmark);
        characters.benchmarkRefined = config.refine;
        job.progress.update(
            3, "benchmark: IoU " + fixedDigits(characters.benchmark->written.iou, 3) +
                   " (round pen " + fixedDigits(characters.benchmark->roundPen.iou, 3) + ")");
    } catch (const InputError& error) {
        characters.note = std::string("Whole characters could not be written: ") + error.what();
        job.progress.note("characters: " + characters.note);
    }
}

}  // namespace calligraphy
