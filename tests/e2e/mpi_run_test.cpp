// SPDX-License-Identifier: Apache-2.0
// calligraphy-mpi through mpirun, on a tiny two-class configuration: on 1, 2 and 3 ranks it
// writes the files of the single-process `--batch run`; a rank killed with SIGKILL ends the
// job naming the rank and its task, and --resume keeps the finished tasks and ends with the same
// files again.

#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <thread>

#include "support/run_folders.h"
#include "support/run_studio.h"
#include "support/test_files.h"

namespace fs = std::filesystem;
namespace support = calligraphy::testing;
using support::contains;
using support::quoted;

namespace {

const fs::path& workFolder() {
    static const fs::path folder = support::freshFolder("mpi-run");
    return folder;
}

// Two islands (learning.islands), so that the ranks' runs, their checkpoints and a resume
// across a migration are checked against the single process's too.
const fs::path& tinyConfig() {
    static const fs::path file = [] {
        const fs::path path = workFolder() / "two.json";
        std::ofstream(path) << R"({
          "description": "mpi e2e test",
          "classes": ["heng", "duanpie"],
          "evaluator": {"epochs": 1},
          "classifier": {"epochs": 1, "per_type": 10, "fakes": 60},
          "verification": {"strokes_per_grade": 5},
          "learning": {"population": 6, "generations": 12, "samples": 2, "checkpoint_every": 2,
                       "islands": 2, "migration_interval": 3},
          "render": {"width": 192, "height": 108},
          "characters": {"enabled": false}
        })";
        return path;
    }();
    return file;
}

// The same settings for all nine classes, so that the characters step writes: five characters
// of showcase to refine, in two tasks (four characters a task).
const fs::path& nineClassConfig() {
    static const fs::path file = [] {
        const fs::path path = workFolder() / "nine.json";
        std::ofstream(path) << R"({
          "description": "mpi e2e test, characters",
          "evaluator": {"epochs": 1},
          "classifier": {"epochs": 1, "per_type": 10, "fakes": 60},
          "verification": {"strokes_per_grade": 5},
          "learning": {"population": 6, "generations": 4, "samples": 2, "checkpoint_every": 2},
          "render": {"width": 192, "height": 108},
          "characters": {"text": "永和九年岁"}
        })";
        return path;
    }();
    return file;
}

// CI runs as root, which mpirun refuses unless told; one thread per rank, as on a cluster node
// shared by several ranks.
support::ProcessResult runOnRanks(int ranks, const fs::path& out, const std::string& extra = "",
                                  const std::string& environment = "",
                                  const fs::path& config = tinyConfig()) {
    return support::runCommand(environment + " mpirun --allow-run-as-root --oversubscribe -np " +
                               std::to_string(ranks) + " -x CALLIGRAPHY_THREADS=1 " +
                               quoted(CALLIGRAPHY_MPI) + " run --config " + quoted(config) +
                               " --out " + quoted(out) + extra + " </dev/null");
}

fs::path runInOneProcess(const fs::path& config, const std::string& name,
                         const std::string& extra = "") {
    const fs::path path = workFolder() / name;
    const auto result = support::runStudio("--batch run --config " + quoted(config) + " --out " +
                                           quoted(path) + extra);
    EXPECT_EQ(result.status, 0) << result.err;
    return path;
}

const fs::path& singleProcessRun() {
    static const fs::path out = runInOneProcess(tinyConfig(), "single");
    return out;
}

std::string cacheKey(const fs::path& out) {
    return support::summaryWithoutTimings(out)["evaluator_cache"]["key"];
}

// The same run as the single-process one: every file (durations apart), the summary, and the
// evaluators' weights (their files also hold the seconds training took). In a resumed run the
// evaluators an earlier session trained count as cached, as in a resumed `--batch run`.
// (With a cache both runs share, the evaluators are the same files.)
void expectSameRunAs(const fs::path& reference, const fs::path& out, bool evaluatorsCached) {
    const std::set<std::string> skipped{"timings.json", "tasks.json", "report.html", "summary.json",
                                        "evaluators"};
    const auto a = support::filesUnder(reference, skipped), b = support::filesUnder(out, skipped);
    EXPECT_GT(a.size(), 20u);
    for (const auto& [path, bytes] : a) {
        const auto it = b.find(path);
        ASSERT_NE(it, b.end()) << out << ": " << path << " is missing";
        EXPECT_TRUE(it->second == bytes) << out << ": " << path << " differs";
    }
    EXPECT_EQ(a.size(), b.size());
    nlohmann::json expected = support::summaryWithoutTimings(reference);
    for (nlohmann::json& entry : expected["classes"]) {
        entry["evaluator"]["from_cache"] = evaluatorsCached;
    }
    EXPECT_EQ(expected, support::summaryWithoutTimings(out));
    if (!fs::exists(reference / "evaluators")) {
        return;
    }
    for (const nlohmann::json& entry : expected["classes"]) {
        const calligraphy::StrokeClass stroke =
            *calligraphy::strokeClassFromId(entry["class"].get<std::string>());
        EXPECT_TRUE(support::sameEvaluatorWeights(reference / "evaluators" / cacheKey(reference),
                                                  out / "evaluators" / cacheKey(out), stroke))
            << calligraphy::strokeClassId(stroke);
    }
}

void expectSameRun(const fs::path& out, bool resumed = false) {
    expectSameRunAs(singleProcessRun(), out, resumed);
}

// mpirun may return before the rank 0 it killed has fully gone; the run folder's lock (which
// names rank 0's process) is free once it has.
void waitForTheLockHolderToEnd(const fs::path& out) {
    std::ifstream lock(out / ".calligraphy-lock");
    long pid = 0;
    if (!(lock >> pid)) {
        return;
    }
    for (int i = 0; i < 300 && fs::exists("/proc/" + std::to_string(pid)); ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
}

}  // namespace

TEST(MpiRun, OnOneTwoOrThreeRanksItWritesTheFilesOfTheSingleProcessRun) {
    for (const int ranks : {1, 2, 3}) {
        const fs::path out = workFolder() / ("np" + std::to_string(ranks));
        const auto result = runOnRanks(ranks, out);
        ASSERT_EQ(result.status, 0) << result.err;
        EXPECT_TRUE(contains(result.err, "tasks: 7 on " + std::to_string(ranks) + " rank"))
            << result.err;
        EXPECT_TRUE(contains(result.out, "run: finished")) << result.out;
        expectSameRun(out);
        // Where each task ran.
        const auto log = nlohmann::json::parse(support::fileBytes(out / "tasks.json"));
        EXPECT_EQ(log["ranks"], ranks);
        EXPECT_EQ(log["tasks"].size(), 7u);  // the classifier, two evaluators, learnings, renders
    }
}

TEST(MpiRun, WithCharactersTheRendersAndTheRefinementRunOnTheRanksAndTheFilesStayTheSame) {
    // The evaluators and the classifier trained once, by the single-process run (the tests
    // above train them on the ranks).
    const std::string cache = " --cache " + quoted(workFolder() / "nine-cache");
    const fs::path reference = runInOneProcess(nineClassConfig(), "single-nine", cache);
    const fs::path out = workFolder() / "nine-np2";
    const auto result = runOnRanks(2, out, cache, "", nineClassConfig());
    ASSERT_EQ(result.status, 0) << result.err;
    // 9 learnings, 9 renders, 2 refinements.
    EXPECT_TRUE(contains(result.err, "tasks: 20 on 2 ranks")) << result.err;
    EXPECT_TRUE(contains(result.err, "refinement showcase-refined 1-4 finished")) << result.err;
    EXPECT_TRUE(contains(result.err, "refinement showcase-refined 5-5 finished")) << result.err;
    EXPECT_TRUE(contains(result.err, "render hengzhegou finished")) << result.err;
    EXPECT_TRUE(fs::exists(out / "characters" / "showcase-refined" / "U+6C38.png"));
    expectSameRunAs(reference, out, true);
}

TEST(MpiRun, ARankKilledMidTaskEndsTheJobNamingItAndResumeRerunsOnlyTheRest) {
    const fs::path out = workFolder() / "killed";
    // The ranks' scratch folders in a TMPDIR of the test's own, to see what the killed ones left.
    const fs::path tmp = workFolder() / "killed-tmp";
    fs::create_directories(tmp);
    const std::string tmpdir = "TMPDIR=" + quoted(tmp);
    const auto scratchFolders = [&] {
        int count = 0;
        for (const fs::directory_entry& entry : fs::directory_iterator(tmp)) {
            count += entry.path().filename().string().rfind("calligraphy-mpi-", 0) == 0 ? 1 : 0;
        }
        return count;
    };
    const auto killed = runOnRanks(2, out, "", tmpdir + " CALLIGRAPHY_TEST_KILL_RANK=1:5");
    EXPECT_NE(killed.status, 0);
    EXPECT_TRUE(contains(killed.err, "rank 1 (pid ")) << killed.err;
    EXPECT_TRUE(contains(killed.err, "was running learning ")) << killed.err;
    EXPECT_FALSE(fs::exists(out / "report.html"));
    waitForTheLockHolderToEnd(out);
    EXPECT_GE(scratchFolders(), 1) << "a killed rank cannot remove its scratch folder";

    const auto resumed = runOnRanks(2, out, " --resume", tmpdir);
    ASSERT_EQ(resumed.status, 0) << resumed.err;
    // The resumed job's ranks removed what the killed ones left, and their own when done.
    EXPECT_EQ(scratchFolders(), 0);
    // The evaluators and the classifier were finished before the kill: not run again.
    EXPECT_FALSE(contains(resumed.err, ": evaluator ")) << resumed.err;
    EXPECT_FALSE(contains(resumed.err, ": classifier")) << resumed.err;
    EXPECT_TRUE(contains(resumed.err, ": learning ")) << resumed.err;
    expectSameRun(out, true);
}

TEST(MpiRun, CtrlCStopsEveryRankWithItsCheckpointAndResumeEndsTheSame) {
    const fs::path out = workFolder() / "interrupted";
    // SIGINT raised in rank 0 (through its real handler, as Ctrl-C would) after 14 learning
    // generations of the two ranks together: both classes are mid-learning.
    const auto stopped = runOnRanks(2, out, " --interrupt-after-generations 14");
    EXPECT_NE(stopped.status, 0);
    EXPECT_TRUE(contains(stopped.err, "stopped after generation")) << stopped.err;
    EXPECT_TRUE(contains(stopped.err, "continue with mpirun")) << stopped.err;
    int checkpoints = 0;
    for (const char* id : {"heng", "duanpie"}) {
        checkpoints += fs::exists(out / "run" / id / "checkpoint") ? 1 : 0;
    }
    EXPECT_GE(checkpoints, 1);
    EXPECT_FALSE(fs::exists(out / "report.html"));
    waitForTheLockHolderToEnd(out);

    const auto resumed = runOnRanks(2, out, " --resume");
    ASSERT_EQ(resumed.status, 0) << resumed.err;
    EXPECT_TRUE(contains(resumed.err, " (from generation ")) << resumed.err;
    expectSameRun(out, true);
}
