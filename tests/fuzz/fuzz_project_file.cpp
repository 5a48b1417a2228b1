// SPDX-License-Identifier: Apache-2.0
// libFuzzer harness: the studio's project.json (learning/studio_project.h
// parseStudioProjectJson, the parser the studio's Open Project runs). A project that is accepted
// must print (studioProjectJson) to a project.json that reads back the same. The files it names
// are the evaluator model and checkpoint decoders, fuzzed by their own harnesses.
#include <cstdlib>

#include "fuzz_support.h"
#include "learning/studio_project.h"

namespace {

using namespace calligraphy;

bool same(const LearnSettings& a, const LearnSettings& b) {
    return a.stroke == b.stroke && a.generations == b.generations &&
           a.populationSize == b.populationSize && a.samples == b.samples && a.points == b.points &&
           a.F == b.F && a.Cr == b.Cr && a.seed == b.seed && a.order == b.order &&
           a.writer == b.writer && a.fitness == b.fitness;
}

bool same(const std::vector<StudioProjectEntry>& a, const std::vector<StudioProjectEntry>& b) {
    if (a.size() != b.size()) {
        return false;
    }
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (a[i].stroke != b[i].stroke || a[i].file != b[i].file) {
            return false;
        }
    }
    return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    fuzz::refusingOnlyWithInputError([&] {
        const StudioProjectManifest project =
            parseStudioProjectJson(fuzz::textOf(data, size), "project.json");
        const StudioProjectManifest again = fuzz::mustAccept(
            [&] { return parseStudioProjectJson(studioProjectJson(project), "printed"); });
        const TrainingOptions& t = project.trainingOptions;
        const TrainingOptions& u = again.trainingOptions;
        if (!same(project.learnSettings, again.learnSettings) || t.maxEpochs != u.maxEpochs ||
            t.patience != u.patience || t.seed != u.seed ||
            !same(project.evaluators, again.evaluators) || !same(project.runs, again.runs)) {
            std::abort();
        }
    });
    return 0;
}
