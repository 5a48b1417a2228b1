// Step 7 of the main job (issue 15): whole characters from the learnt models — the showcase
// text placed and refined, and the benchmark set — written by the kinematic arm into
// DIR/characters/ and measured against the font's glyphs.

#include <algorithm>

#include "characters/benchmark_set.h"
#include "core/errors.h"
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
    characters.folder = job.options.out / "characters";
    const std::vector<std::uint32_t> benchmark = characterBenchmarkSet(*job.dataset);
    job.progress.beginStep(7, kMainJobSteps, "characters",
                           config.text + " placed and refined, " +
                               std::to_string(benchmark.size()) + " benchmark characters" +
                               (config.refine ? " refined" : "") + " → " +
                               characters.folder.string(),
                           3);

    TextJob base;
    base.models = job.options.out / "run";
    base.composition.seed = job.config.seed;
    base.refinement.seed = job.config.seed;
    base.columns = static_cast<int>(std::min<std::size_t>(10, characters.showcase.size()));
    const auto run = [&](TextJob text, const std::string& folder, bool refine) {
        text.out = characters.folder / folder;
        text.refinement.enabled = refine;
        return runTextJob(*job.dataset, text);
    };
    try {
        TextJob showcase = base;
        showcase.characters = characters.showcase;
        characters.showcasePlaced = run(showcase, "showcase-placed", false);
        job.progress.update(
            1, "showcase placed: IoU " + fixedDigits(characters.showcasePlaced->written.iou, 3));
        characters.showcaseRefined = run(showcase, "showcase-refined", true);
        job.progress.update(
            2, "showcase refined: IoU " + fixedDigits(characters.showcaseRefined->written.iou, 3));
        TextJob set = base;
        set.characters = benchmark;
        set.columns = 10;
        set.characterImages = false;
        characters.benchmark = run(set, "benchmark", config.refine);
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
