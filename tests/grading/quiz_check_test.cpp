// SPDX-License-Identifier: Apache-2.0
// The stroke-order quiz check (grading/quiz_check.h) on the shipped dataset's test split: real
// medians written by a seeded hand are accepted, the same reversed are flagged backwards,
// other types' medians moved onto the stroke are rejected, and known bad attempts get the
// right hint.

#include "grading/quiz_check.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "core/errors.h"
#include "grading/written_by_hand.h"
#include "strokes/dataset_file.h"

namespace calligraphy::grading {
namespace {

using testing::writtenByHand;

// At most this many test strokes per type, spread over the split (the big types have
// thousands; the figures are stable well below that).
constexpr std::size_t kPerType = 100;

std::vector<StrokeRef> sampleOf(const StrokeDataset& dataset, StrokeClass type) {
    const std::vector<StrokeRef>& all = dataset.strokesOf(type, Split::Test);
    std::vector<StrokeRef> picked;
    const std::size_t step = std::max<std::size_t>(1, all.size() / kPerType);
    for (std::size_t i = 0; i < all.size() && picked.size() < kPerType; i += step) {
        picked.push_back(all[i]);
    }
    return picked;
}

Path moved(const Path& path, const PathPoint& to) {
    const PathPoint from = centroid(path);
    Path out;
    for (const PathPoint& p : path) {
        out.push_back({p.x - from.x + to.x, p.y - from.y + to.y});
    }
    return out;
}

struct Tally {
    std::size_t total = 0, hits = 0;
    double rate() const { return total ? static_cast<double>(hits) / total : 1.0; }
};

TEST(QuizCheck, RealStrokesAcceptedReversedFlaggedOtherTypesRejected) {
    const StrokeDataset& dataset = defaultDataset();
    std::mt19937_64 random(20190610);
    Tally accepted, backwards, wrongRejected;
    std::map<std::string, int> whyRejected, whyNotBackwards, whyWrongAccepted;
    std::vector<StrokeRef> everyone;
    for (const StrokeClassInfo& info : strokeTypeTable()) {
        for (const StrokeRef ref : sampleOf(dataset, info.stroke)) {
            everyone.push_back(ref);
        }
    }
    std::uniform_int_distribution<std::size_t> pick(0, everyone.size() - 1);
    for (const StrokeClassInfo& info : strokeTypeTable()) {
        Tally typeAccepted, typeBackwards, typeWrong;
        for (const StrokeRef ref : sampleOf(dataset, info.stroke)) {
            const CharacterRecord& character = dataset.character(ref);
            const Polyline& median = dataset.stroke(ref).median;
            const Path written = writtenByHand(median, random);
            const QuizCheck forwards = checkPathAgainstMedian(written, character, ref.stroke);
            ++typeAccepted.total;
            typeAccepted.hits += forwards.accepted;
            if (!forwards.accepted) {
                ++whyRejected[std::string(info.id) + ":" +
                              std::string(quizProblemId(forwards.problem))];
            }
            const QuizCheck back = checkPathAgainstMedian(reversed(written), character, ref.stroke);
            ++typeBackwards.total;
            typeBackwards.hits += back.problem == QuizProblem::Backwards;
            if (back.problem != QuizProblem::Backwards) {
                ++whyNotBackwards[std::string(info.id) + ":" +
                                  std::string(quizProblemId(back.problem))];
            }
            // Another type's real median, moved onto this stroke's centroid.
            StrokeRef other = everyone[pick(random)];
            while (dataset.stroke(other).type == dataset.stroke(ref).type) {
                other = everyone[pick(random)];
            }
            const Path impostor = moved(writtenByHand(dataset.stroke(other).median, random),
                                        centroid(toPath(median)));
            const QuizCheck wrong = checkPathAgainstMedian(impostor, character, ref.stroke);
            ++typeWrong.total;
            typeWrong.hits += !wrong.accepted;
            if (wrong.accepted) {
                ++whyWrongAccepted[std::string(info.id) + "<-" +
                                   strokeClassId(*dataset.stroke(other).type)];
            }
        }
        std::printf(
            "%-18s n=%4zu accepted %5.1f %%  backwards %5.1f %%  other type rejected %5.1f %%\n",
            std::string(info.id).c_str(), typeAccepted.total, 100 * typeAccepted.rate(),
            100 * typeBackwards.rate(), 100 * typeWrong.rate());
        accepted.total += typeAccepted.total;
        accepted.hits += typeAccepted.hits;
        backwards.total += typeBackwards.total;
        backwards.hits += typeBackwards.hits;
        wrongRejected.total += typeWrong.total;
        wrongRejected.hits += typeWrong.hits;
    }
    std::printf(
        "all %zu strokes: accepted %.1f %%, reversed flagged backwards %.1f %%, other "
        "type rejected %.1f %%\n",
        accepted.total, 100 * accepted.rate(), 100 * backwards.rate(), 100 * wrongRejected.rate());
    for (const auto& [why, n] : whyRejected)
        std::printf("  rejected %s: %d\n", why.c_str(), n);
    for (const auto& [why, n] : whyNotBackwards)
        std::printf("  not backwards %s: %d\n", why.c_str(), n);
    for (const auto& [why, n] : whyWrongAccepted)
        std::printf("  wrong accepted %s: %d\n", why.c_str(), n);
    EXPECT_GE(accepted.rate(), 0.97);
    EXPECT_GE(backwards.rate(), 0.97);
    EXPECT_GE(wrongRejected.rate(), 0.95);
}

const CharacterRecord& characterOf(const char* utf8) {
    const StrokeDataset& dataset = defaultDataset();
    const auto index = dataset.findCharacter(utf8);
    EXPECT_TRUE(index.has_value()) << utf8;
    return dataset.characters()[*index];
}

Path medianPath(const CharacterRecord& character, int stroke) {
    return toPath(character.strokes[static_cast<std::size_t>(stroke)].median);
}

// The path with more points between its vertices (a pen's sampling), for the bad attempts
// built from sparse medians.
Path dense(const Path& path) {
    return resampleEvenly(path, 80);
}

// 永: 点, 横折钩, 横撇, 撇, 捺.
TEST(QuizCheck, ALoopIsRejectedAsALoop) {
    const CharacterRecord& yong = characterOf("永");
    const Path na = dense(medianPath(yong, 4));
    Path loop(na.begin(), na.begin() + 40);
    const PathPoint at = loop.back();
    for (int i = 1; i <= 40; ++i) {  // a full circle of radius 50 units, then on along the 捺
        const double a = 2 * M_PI * i / 40;
        loop.push_back({at.x + 50 * std::sin(a), at.y + 50 * (1 - std::cos(a))});
    }
    loop.insert(loop.end(), na.begin() + 40, na.end());
    const QuizCheck check = checkPathAgainstMedian(loop, yong, 4);
    EXPECT_FALSE(check.accepted);
    EXPECT_EQ(check.problem, QuizProblem::Loop) << check.hint;
    EXPECT_NE(check.hint.find("loop"), std::string::npos);
}

TEST(QuizCheck, AScribbleIsRejectedAsAScribble) {
    const CharacterRecord& yong = characterOf("永");
    const Path na = dense(medianPath(yong, 4));
    Path scribble(na.begin(), na.begin() + 40);
    const PathPoint at = scribble.back();
    for (int i = 0; i < 5; ++i) {  // back and forth across the stroke five times
        scribble.push_back({at.x - 90, at.y + 60});
        scribble.push_back({at.x + 40, at.y - 30});
    }
    scribble.insert(scribble.end(), na.begin() + 40, na.end());
    const QuizCheck check = checkPathAgainstMedian(dense(scribble), yong, 4);
    EXPECT_FALSE(check.accepted);
    EXPECT_EQ(check.problem, QuizProblem::Scribble) << check.hint;
    EXPECT_NE(check.hint.find("smooth"), std::string::npos);
}

TEST(QuizCheck, TwoStrokesJoinedAreRejectedAsJoined) {
    const CharacterRecord& yong = characterOf("永");
    for (const int first : {0, 2, 3}) {
        Path joined = medianPath(yong, first);
        const Path next = medianPath(yong, first + 1);
        joined.insert(joined.end(), next.begin(), next.end());
        const QuizCheck check = checkPathAgainstMedian(dense(joined), yong, first);
        EXPECT_FALSE(check.accepted) << first;
        EXPECT_EQ(check.problem, QuizProblem::JoinedStrokes) << first << ": " << check.hint;
        EXPECT_NE(check.hint.find("lift the brush"), std::string::npos);
    }
}

TEST(QuizCheck, AMissingHookIsNamed) {
    const CharacterRecord& yong = characterOf("永");
    Path noHook = medianPath(yong, 1);  // 横折钩: its last vertex is the hook's tip
    noHook.pop_back();
    const QuizCheck check = checkPathAgainstMedian(dense(noHook), yong, 1);
    EXPECT_FALSE(check.accepted);
    EXPECT_EQ(check.problem, QuizProblem::HookMissing) << check.hint;
    EXPECT_NE(check.hint.find("hook"), std::string::npos);
    EXPECT_TRUE(check.measures.medianHasHook);
    // With the hook it passes.
    EXPECT_TRUE(checkPathAgainstMedian(dense(medianPath(yong, 1)), yong, 1).accepted);
}

TEST(QuizCheck, ALaterStrokeIsRejectedAsWrongOrder) {
    const CharacterRecord& yong = characterOf("永");
    const QuizCheck check = checkPathAgainstMedian(dense(medianPath(yong, 4)), yong, 0);
    EXPECT_FALSE(check.accepted);
    EXPECT_EQ(check.problem, QuizProblem::WrongOrder) << check.hint;
    EXPECT_EQ(check.matchesStroke, 4);
    EXPECT_NE(check.hint.find("later stroke, stroke 5"), std::string::npos) << check.hint;
    // Checked on its own (no order), it is simply not the asked stroke.
    QuizRules alone;
    alone.checkOrder = false;
    const QuizCheck unordered = checkPathAgainstMedian(dense(medianPath(yong, 4)), yong, 0, alone);
    EXPECT_FALSE(unordered.accepted);
    EXPECT_NE(unordered.problem, QuizProblem::WrongOrder);
}

TEST(QuizCheck, HintsSayWhereAndWhichWay) {
    const CharacterRecord& yi = characterOf("一");
    const Path heng = dense(medianPath(yi, 0));
    const QuizCheck back = checkPathAgainstMedian(reversed(heng), yi, 0);
    EXPECT_EQ(back.problem, QuizProblem::Backwards);
    EXPECT_EQ(back.hint, "written backwards: start at the left end");

    Path late = heng;  // begun a third of the way along
    late.erase(late.begin(), late.begin() + 27);
    const QuizCheck shortOne = checkPathAgainstMedian(late, yi, 0);
    EXPECT_FALSE(shortOne.accepted);
    EXPECT_EQ(shortOne.problem, QuizProblem::StartOff) << shortOne.hint;
    EXPECT_EQ(shortOne.hint, "start further to the left");

    Path half(heng.begin(), heng.begin() + 36);
    const QuizCheck tooShort = checkPathAgainstMedian(half, yi, 0);
    EXPECT_EQ(tooShort.problem, QuizProblem::TooShort) << tooShort.hint;

    Path high = heng;
    for (PathPoint& p : high) {
        p.y += 300;
    }
    const QuizCheck moved = checkPathAgainstMedian(high, yi, 0);
    EXPECT_EQ(moved.problem, QuizProblem::StartOff);
    EXPECT_EQ(moved.hint, "start lower");

    const QuizCheck good = checkPathAgainstMedian(heng, yi, 0);
    EXPECT_TRUE(good.accepted);
    EXPECT_EQ(good.problem, QuizProblem::None);
    EXPECT_EQ(quizProblemId(good.problem), "none");
}

TEST(QuizCheck, BadInputIsRefusedWithTheReason) {
    const CharacterRecord& yi = characterOf("一");
    const auto refused = [&](const Path& path, const std::string& words) {
        try {
            (void)checkPathAgainstMedian(path, yi, 0);
            ADD_FAILURE() << "accepted: " << words;
        } catch (const InputError& error) {
            EXPECT_NE(std::string(error.what()).find(words), std::string::npos) << error.what();
        }
    };
    refused({}, "0 point(s)");
    refused({{100, 400}}, "1 point(s)");
    refused({{100, 400}, {100, 400}}, "one place");
    refused({{100, 400}, {std::nan(""), 400}}, "NaN");
    refused({{100, 400}, {1e7, 400}}, "far outside");
    refused(Path(1000000, PathPoint{100, 400}), "at most 100000");
    EXPECT_THROW((void)checkPathAgainstMedian({{1, 2}, {3, 4}}, yi, 1), InputError);
    EXPECT_THROW((void)checkPathAgainstMedian({{1, 2}, {3, 4}}, yi, -1), InputError);
    // The Point2 form is the same check.
    std::vector<Point2> points;
    for (const PathPoint& p : dense(medianPath(yi, 0))) {
        points.push_back({static_cast<float>(p.x), static_cast<float>(p.y)});
    }
    EXPECT_TRUE(checkStrokeAgainstMedian(points, yi, 0).accepted);
}

TEST(PathMeasures, FrechetRespectsOrderAndIsASymmetricLeash) {
    const Path a{{0, 0}, {1, 0}, {2, 0}};
    const Path b{{0, 1}, {1, 1}, {2, 1}};
    EXPECT_DOUBLE_EQ(discreteFrechet(a, b), 1.0);
    EXPECT_DOUBLE_EQ(discreteFrechet(b, a), 1.0);
    EXPECT_DOUBLE_EQ(discreteFrechet(a, reversed(a)), 2.0);
    EXPECT_DOUBLE_EQ(discreteFrechet(a, a), 0.0);
    const Path even = resampleEvenly({{0, 0}, {10, 0}}, 11);
    ASSERT_EQ(even.size(), 11u);
    EXPECT_DOUBLE_EQ(even[3].x, 3.0);
    const Turning square = pathTurning({{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}, {1, 0}});
    EXPECT_NEAR(square.signedTotal, 2 * M_PI, 1e-12);
    EXPECT_NEAR(square.absoluteTotal, 2 * M_PI, 1e-12);
}

}  // namespace
}  // namespace calligraphy::grading
