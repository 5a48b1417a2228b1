// SPDX-License-Identifier: Apache-2.0
// The whole grade with trained models (evaluators and classifier), on real test-split strokes
// written by a seeded hand (written_by_hand.h) with the robot's brush: accepted, reversed
// flagged backwards, other types' medians rejected. Trained models take minutes to make, so
// the test runs only where CALLIGRAPHY_GRADING_MODELS names a models folder (<class>.cae and
// stroke-types.cls, e.g. a `run` folder's evaluator cache) and is skipped otherwise; the
// median rules alone are quiz_check_test's, which always runs.

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <map>
#include <random>

#include "grading/stroke_grade.h"
#include "grading/written_by_hand.h"
#include "strokes/dataset_file.h"

namespace calligraphy::grading {
namespace {

constexpr std::size_t kPerType = 100;

PenStroke pen(const Path& path) {
    PenStroke stroke;
    for (const PathPoint& p : path) {
        stroke.push_back({p.x, p.y, 0.5, std::nullopt});
    }
    return stroke;
}

TEST(ModelAgreement, TrainedModelsAcceptRealStrokesAndRejectOthers) {
    const char* folder = std::getenv("CALLIGRAPHY_GRADING_MODELS");
    if (!folder || !*folder) {
        GTEST_SKIP() << "set CALLIGRAPHY_GRADING_MODELS to a folder of trained models";
    }
    const StrokeDataset& dataset = defaultDataset();
    GradingModels models = GradingModels::loadFolder(dataset, folder);
    std::mt19937_64 random(20190610);
    std::size_t total = 0, accepted = 0, clean = 0, backwards = 0, rejected = 0;
    std::map<std::string, int> why;
    std::vector<StrokeRef> others;
    for (const StrokeClass type : models.evaluatedTypes()) {
        const auto& refs = dataset.strokesOf(type, Split::Test);
        others.insert(others.end(), refs.begin(),
                      refs.begin() + std::min<std::size_t>(refs.size(), kPerType));
    }
    std::uniform_int_distribution<std::size_t> pick(0, others.size() - 1);
    for (const StrokeClass type : models.evaluatedTypes()) {
        const auto& refs = dataset.strokesOf(type, Split::Test);
        const std::size_t step = std::max<std::size_t>(1, refs.size() / kPerType);
        std::size_t n = 0, ok = 0, cleanOk = 0, back = 0, wrong = 0;
        for (std::size_t i = 0; i < refs.size() && n < kPerType; i += step, ++n) {
            const StrokeRef ref = refs[i];
            const CharacterRecord& character = dataset.character(ref);
            // The median itself, written with the brush (a point every 10 font units) ...
            const Path median = toPath(dataset.stroke(ref).median);
            const Path traced =
                resampleEvenly(median, std::max(2, static_cast<int>(pathLength(median) / 10) + 1));
            const StrokeGrade exact = gradeStroke(pen(traced), character, ref.stroke, &models);
            cleanOk += exact.accepted;
            if (!exact.accepted) {
                ++why["median " + strokeClassId(type) + ":" + exact.problem];
            }
            // ... and as the seeded hand writes it.
            const Path written = testing::writtenByHand(dataset.stroke(ref).median, random);
            const StrokeGrade forwards = gradeStroke(pen(written), character, ref.stroke, &models);
            ok += forwards.accepted;
            if (!forwards.accepted) {
                ++why["by hand " + strokeClassId(type) + ":" + forwards.problem];
            }
            back += gradeStroke(pen(reversed(written)), character, ref.stroke, &models).problem ==
                    "backwards";
            StrokeRef other = others[pick(random)];
            while (dataset.stroke(other).type == dataset.stroke(ref).type) {
                other = others[pick(random)];
            }
            const Path impostor = testing::writtenByHand(dataset.stroke(other).median, random);
            const PathPoint from = centroid(impostor),
                            to = centroid(toPath(dataset.stroke(ref).median));
            Path moved;
            for (const PathPoint& p : impostor) {
                moved.push_back({p.x - from.x + to.x, p.y - from.y + to.y});
            }
            wrong += !gradeStroke(pen(moved), character, ref.stroke, &models).accepted;
        }
        std::printf(
            "%-14s n=%3zu median accepted %5.1f %%  by hand accepted %5.1f %%  "
            "backwards %5.1f %%  other type rejected %5.1f %%\n",
            strokeClassId(type).c_str(), n, 100.0 * cleanOk / n, 100.0 * ok / n, 100.0 * back / n,
            100.0 * wrong / n);
        clean += cleanOk;
        total += n;
        accepted += ok;
        backwards += back;
        rejected += wrong;
    }
    std::printf(
        "all %zu: medians accepted %.1f %%, by hand accepted %.1f %%, reversed flagged "
        "backwards %.1f %%, other type rejected %.1f %%\n",
        total, 100.0 * clean / total, 100.0 * accepted / total, 100.0 * backwards / total,
        100.0 * rejected / total);
    for (const auto& [reason, count] : why) {
        std::printf("  not accepted %s: %d\n", reason.c_str(), count);
    }
    EXPECT_GE(static_cast<double>(clean) / total, 0.97);
    EXPECT_GE(static_cast<double>(accepted) / total, 0.90);
    EXPECT_GE(static_cast<double>(backwards) / total, 0.97);
    EXPECT_GE(static_cast<double>(rejected) / total, 0.95);
}

}  // namespace
}  // namespace calligraphy::grading
