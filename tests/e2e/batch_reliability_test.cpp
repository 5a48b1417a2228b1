// SPDX-License-Identifier: Apache-2.0
// What a hostile probe broke, through the real binary: nothing lost on a full disk
// (a small tmpfs filled to the last block), nobody's folder overwritten (a folder is a run
// folder only by the mark the project writes), every output place checked before any work,
// `dataset build`'s type errors named, no non-finite or absurd number in a machine program, and
// the weak spots: invalid UTF-8, long quoted keys, odd lock files, empty paths, reachability
// before composing, `score` on an empty folder, a video stopped by SIGTERM.
//
// No test here learns or trains: the run folders are written directly, and every refusal comes
// before any work, so each case takes a fraction of a second.

#include <gtest/gtest.h>

#include <sys/mount.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "../export/learned_run_fixture.h"
#include "../render/render_fixture.h"
#include "support/run_studio.h"
#include "support/test_files.h"

using calligraphy::testing::contains;
using calligraphy::testing::freshFolder;
using calligraphy::testing::quoted;
using calligraphy::testing::runCommand;
using calligraphy::testing::runStudio;
namespace fs = std::filesystem;
namespace ct = calligraphy::testing;

namespace {

std::string bytesOf(const fs::path& file) {
    std::ifstream stream(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(stream), std::istreambuf_iterator<char>()};
}

void put(const fs::path& file, const std::string& text) {
    fs::create_directories(file.parent_path());
    std::ofstream(file, std::ios::binary) << text;
}

// Exit status 2 and a one-line reason holding every part.
void expectRefused(const ct::ProcessResult& result, const std::vector<std::string>& parts,
                   const std::string& what) {
    EXPECT_EQ(result.status, 2) << what << "\nsaid: " << result.err;
    for (const std::string& part : parts) {
        EXPECT_TRUE(contains(result.err, part))
            << what << "\nwanted: " << part << "\nsaid: " << result.err;
    }
    // One reason, on one line (progress lines before it are fine).
    std::size_t reasons = 0;
    std::istringstream lines(result.err);
    for (std::string line; std::getline(lines, line);) {
        reasons += line.rfind("calligraphy-studio: ", 0) == 0 ? 1 : 0;
    }
    EXPECT_EQ(reasons, 1u) << result.err;
    EXPECT_EQ(result.err.back(), '\n') << result.err;
}

// Every file under `folder` whose name marks a writer's temporary.
std::vector<std::string> temporariesUnder(const fs::path& folder) {
    std::vector<std::string> found;
    for (const auto& entry : fs::recursive_directory_iterator(folder)) {
        const std::string name = entry.path().filename().string();
        if (contains(name, ".partial-") || contains(name, ".tmp-") ||
            contains(name, ".calligraphy-probe-")) {
            found.push_back(entry.path().string());
        }
    }
    return found;
}

// A run folder with a hengzhegou model (render fixture) and heng and na (export fixture).
fs::path modelRun(const std::string& name) {
    const fs::path run = freshFolder(name) / "run";
    ct::writeTestRun(run);
    put(run / "hengzhegou" / "model.json", ct::hengzhegouModelJson());
    return run;
}

const std::string kSmallVideo = " --class hengzhegou --size 160x90 --fps 10 --speed 2 --hold 0.5";

// ------------------------------------------------------------------------------------------
// Fault 1 (and 6): a full disk, and a read-only place, as small tmpfs mounts.

// A tmpfs of `size` mounted at a fresh folder, unmounted at the end. Mounting needs root (and
// CAP_SYS_ADMIN): CI runs as root; elsewhere the tests skip, saying why.
class SmallDisk {
  public:
    SmallDisk(const std::string& name, const std::string& options) {
        folder_ = freshFolder(name);
        if (::mount("tmpfs", folder_.c_str(), "tmpfs", 0, options.c_str()) != 0) {
            reason_ = "cannot mount a tmpfs (" + options + ") at " + folder_.string() + ": " +
                      std::strerror(errno) + " (needs root)";
            return;
        }
        mounted_ = true;
    }
    ~SmallDisk() {
        if (mounted_) {
            ::umount2(folder_.c_str(), MNT_DETACH);
        }
    }
    bool mounted() const { return mounted_; }
    const std::string& reason() const { return reason_; }
    const fs::path& folder() const { return folder_; }

    // Fills the disk with one file until fewer than `leave` bytes are free.
    void fill(std::size_t leave = 0) {
        const fs::path filler = folder_ / "filler";
        std::FILE* file = std::fopen(filler.c_str(), "ab");
        ASSERT_NE(file, nullptr);
        std::setvbuf(file, nullptr, _IONBF, 0);
        const std::vector<char> block(4096, 'x');
        while (freeBytes() > leave &&
               std::fwrite(block.data(), 1, block.size(), file) == block.size()) {
        }
        std::fclose(file);
    }
    void empty() { fs::remove(folder_ / "filler"); }

    std::size_t freeBytes() const { return fs::space(folder_).available; }

  private:
    fs::path folder_;
    bool mounted_ = false;
    std::string reason_;
};

TEST(FullDisk, AVideoFailsNamingTheDiskAndTheOldFileStays) {
    const fs::path run = modelRun("reliability-video");
    SmallDisk disk("reliability-full-disk", "size=2m");
    if (!disk.mounted()) {
        GTEST_SKIP() << disk.reason();
    }
    const fs::path old = disk.folder() / "old.avi";
    put(old, "the user's old video");
    disk.fill();
    for (const char* name : {"old.avi", "new.mp4"}) {
        const auto result = runStudio("--batch export video --run " + quoted(run) + kSmallVideo +
                                      " --out " + quoted(disk.folder() / name));
        expectRefused(result, {"disk is full", disk.folder().string()}, name);
        EXPECT_FALSE(contains(result.out, "wrote")) << result.out;
    }
    EXPECT_EQ(bytesOf(old), "the user's old video");
    EXPECT_FALSE(fs::exists(disk.folder() / "new.mp4"));
    EXPECT_FALSE(fs::exists(disk.folder() / "new.avi")) << "no silent AVI instead of the MP4";
    EXPECT_TRUE(temporariesUnder(disk.folder()).empty());

    // Room for the check before the first frame, not for the video: found while writing or in
    // the finished file read back, and still nothing replaced.
    disk.empty();
    disk.fill(320 * 1024);
    const auto half = runStudio("--batch export video --run " + quoted(run) +
                                " --class hengzhegou --size 640x360 --fps 30 --speed 0.5 "
                                "--hold 3 --orbit 30 --out " +
                                quoted(old));
    expectRefused(half, {"old.avi", "nothing was replaced"}, "a video bigger than the room");
    EXPECT_EQ(bytesOf(old), "the user's old video");
    EXPECT_TRUE(temporariesUnder(disk.folder()).empty());
}

TEST(FullDisk, SmallFilesAndLocksSayTheDiskIsFull) {
    SmallDisk disk("reliability-full-files", "size=1m");
    if (!disk.mounted()) {
        GTEST_SKIP() << disk.reason();
    }
    const fs::path old = disk.folder() / "old.png";
    put(old, "the user's picture");
    fs::create_directories(disk.folder() / "run");
    disk.fill();
    const std::string heng =
        quoted(fs::path(CALLIGRAPHY_SOURCE_DIR) / "resources/trajectories/heng.json");
    expectRefused(runStudio("--batch write --trajectory " + heng + " --out " + quoted(old)),
                  {"old.png", "disk is full"}, "write");
    EXPECT_EQ(bytesOf(old), "the user's picture");
    // The lock of a run folder: the reason, not just "cannot write the lock file".
    expectRefused(runStudio("--batch learn --models /nonexistent --class heng --out " +
                            quoted(disk.folder() / "run")),
                  {"lock file", "disk is full"}, "learn");
    EXPECT_TRUE(temporariesUnder(disk.folder()).empty());
}

TEST(ReadOnlyPlace, AVideoIsRefusedBeforeOpenCvIsAskedToOpenThere) {
    // Under the sanitizers this also holds fault 6: OpenCV's VideoWriter, failing to open on a
    // read-only place, leaked in GStreamer, and LeakSanitizer failed the run.
    const fs::path run = modelRun("reliability-read-only-video");
    SmallDisk disk("reliability-read-only", "size=1m");
    if (!disk.mounted()) {
        GTEST_SKIP() << disk.reason();
    }
    ASSERT_EQ(::mount("tmpfs", disk.folder().c_str(), "tmpfs", MS_REMOUNT | MS_RDONLY, "size=1m"),
              0)
        << std::strerror(errno);
    for (const char* name : {"a.mp4", "a.avi"}) {
        expectRefused(runStudio("--batch export video --run " + quoted(run) + kSmallVideo +
                                " --out " + quoted(disk.folder() / name)),
                      {disk.folder().string(), "Read-only file system"}, name);
    }
    expectRefused(runStudio("--batch write-text --models " + quoted(run) + " --text 一 --out " +
                            quoted(disk.folder() / "text")),
                  {"write-text --out", "Read-only file system"}, "write-text");
}

// ------------------------------------------------------------------------------------------
// Fault 2: a folder is a run folder only by the project's mark.

TEST(UsersFolder, RunAndLearnRefuseAFolderWithoutTheMark) {
    const fs::path f = freshFolder("reliability-users-folder");
    put(f / "mine" / "config.json", R"({"my": "settings"})");
    put(f / "mine" / "figures" / "logo.svg", "<svg/>");
    put(f / "mine" / "report.html", "<p>my report</p>");
    expectRefused(runStudio("--batch run --preset quick --out " + quoted(f / "mine")),
                  {"run --out", "mine", "not a run folder", "nothing there is touched"}, "run");
    EXPECT_EQ(bytesOf(f / "mine" / "config.json"), R"({"my": "settings"})");
    EXPECT_EQ(bytesOf(f / "mine" / "report.html"), "<p>my report</p>");
    EXPECT_TRUE(fs::exists(f / "mine" / "figures" / "logo.svg"));

    put(f / "styles" / "heng" / "styles" / "mine.txt", "my notes");
    expectRefused(
        runStudio("--batch learn --models /nonexistent --class heng --out " + quoted(f / "styles")),
        {"learn --out", "not a run folder", "'heng'"}, "learn");
    EXPECT_EQ(bytesOf(f / "styles" / "heng" / "styles" / "mine.txt"), "my notes");
    EXPECT_FALSE(fs::exists(f / "styles" / ".calligraphy-run"));
    EXPECT_FALSE(fs::exists(f / "styles" / ".calligraphy-lock"));

    // A run folder of the other command is not taken either.
    put(f / "main" / ".calligraphy-run", "calligraphy-studio run folder 1\nkind run\n");
    expectRefused(
        runStudio("--batch learn --models /nonexistent --class heng --out " + quoted(f / "main")),
        {"`--batch run`", "not of `--batch learn`"}, "learn into a run folder");
    // Nor a mark of a newer version.
    put(f / "newer" / ".calligraphy-run", "calligraphy-studio run folder 9\nkind learn\n");
    expectRefused(
        runStudio("--batch learn --models /nonexistent --class heng --out " + quoted(f / "newer")),
        {"newer version"}, "a newer mark");
}

TEST(UsersFolder, NewAndEarlierRunFoldersAreMarkedAndTaken) {
    const fs::path f = freshFolder("reliability-marked");
    // A new folder gets the mark as soon as `learn` takes it (then the models are missing).
    const auto fresh = runStudio("--batch learn --models " + quoted(f / "no-models") +
                                 " --class heng --out " + quoted(f / "new"));
    EXPECT_EQ(fresh.status, 2) << fresh.err;
    EXPECT_TRUE(contains(fresh.err, "no-models")) << fresh.err;
    EXPECT_EQ(bytesOf(f / "new" / ".calligraphy-run"),
              "calligraphy-studio run folder 1\nkind learn\n");

    // A learn folder of an earlier version: a class folder with the project's checkpoint.
    put(f / "earlier" / "heng" / "checkpoint", std::string("CSLEARN\r\n\x1a", 10) + "...");
    put(f / "earlier" / "heng" / "history.csv", "generation,mean,min,max,best\n");
    const auto earlier = runStudio("--batch learn --models " + quoted(f / "no-models") +
                                   " --class heng --out " + quoted(f / "earlier"));
    EXPECT_EQ(earlier.status, 2) << earlier.err;
    EXPECT_TRUE(contains(earlier.err, "no-models"))
        << "taken, then the models are missing: " << earlier.err;
    EXPECT_TRUE(fs::exists(f / "earlier" / ".calligraphy-run"));
    EXPECT_TRUE(fs::exists(f / "earlier" / "heng" / "history.csv"));

    // A main-job folder of an earlier version: its config.json exactly as a run writes it.
    const auto printed = runStudio("--batch run --preset quick --print-config");
    ASSERT_EQ(printed.status, 0) << printed.err;
    put(f / "main" / "config.json", printed.out);
    put(f / "main" / "report.html", "<p>an earlier run's report</p>");
    const auto main = runStudio("--batch run --preset quick --out " + quoted(f / "main") +
                                " --cache /proc/no-such-place");
    expectRefused(main, {"/proc/no-such-place"}, "an earlier run folder, taken; a bad cache");
    // ... and as a version before a section was added wrote it (here without "practice").
    std::string older = printed.out;
    const std::size_t section = older.find(",\n  \"practice\": {");
    ASSERT_NE(section, std::string::npos) << older;
    older.erase(section, older.find('}', section) + 1 - section);
    put(f / "older" / "config.json", older);
    expectRefused(runStudio("--batch run --preset quick --out " + quoted(f / "older") +
                            " --cache /proc/no-such-place"),
                  {"/proc/no-such-place"}, "a run folder of a version before a setting");
    // The same config.json with a byte changed is the user's.
    std::string changed = printed.out;
    changed.insert(changed.size() - 2, " ");
    put(f / "changed" / "config.json", changed);
    expectRefused(runStudio("--batch run --preset quick --out " + quoted(f / "changed")),
                  {"not a run folder"}, "a config.json not as a run writes it");
}

// ------------------------------------------------------------------------------------------
// Fault 3: output and cache places checked before any work.

TEST(OutputPlaces, AreCheckedBeforeAnyWork) {
    const fs::path f = freshFolder("reliability-places");
    const fs::path run = modelRun("reliability-places-run");
    put(f / "a-file", "mine");
    const auto started = std::chrono::steady_clock::now();
    expectRefused(
        runStudio("--batch run --preset quick --out " + quoted(f / "r") + " --cache /proc/x"),
        {"evaluator cache", "/proc/x"}, "run --cache");
    expectRefused(
        runStudio("--batch run --preset characters --out " + quoted(f / "r2") + " --cache /proc/x"),
        {"/proc/x"}, "run --preset characters --cache");
    expectRefused(runStudio("--batch write-text --models " + quoted(run) + " --text 一 --out " +
                            quoted(f / "a-file")),
                  {"write-text --out", "a-file", "not a folder"}, "write-text --out a file");
    expectRefused(runStudio("--batch character-benchmark --models " + quoted(run) + " --out " +
                            quoted(f / "a-file")),
                  {"character-benchmark --out", "not a folder"}, "character-benchmark");
    expectRefused(runStudio("--batch write-text --models " + quoted(run) + " --text 一 --out " +
                            quoted(f / "t") + " --video " + quoted(f / "a-file" / "v.mp4")),
                  {"write-text --video", "a-file"}, "write-text --video under a file");
    expectRefused(runStudio("--batch train-evaluator --class heng --epochs 1 --out /proc/x"),
                  {"train-evaluator --out", "/proc/x"}, "train-evaluator");
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    EXPECT_LT(seconds, 60) << "the refusals came after work";
    EXPECT_EQ(bytesOf(f / "a-file"), "mine");
    EXPECT_FALSE(fs::exists(f / "r" / "run"));
}

// ------------------------------------------------------------------------------------------
// Fault 4: `dataset build`'s type errors name the file, the character and the field.

TEST(DatasetBuild, TypeErrorsNameTheFileTheCharacterAndTheField) {
    const fs::path f = freshFolder("reliability-dataset-build");
    const std::string median = R"([[[100, 500], [900, 500]]])";
    const std::string outline = R"(["M 100 480 L 900 480 L 900 520 L 100 520 Z"])";
    const auto build = [&](const std::string& names, const std::string& strokes,
                           const std::string& medians) {
        put(f / "names.json", R"({"names": {"一": )" + names + "}}");
        put(f / "data" / "一.json",
            R"({"strokes": )" + strokes + R"(, "medians": )" + medians + "}");
        return runStudio("--batch dataset build --hanzi-writer-data " + quoted(f / "data") +
                         " --stroke-names " + quoted(f / "names.json") + " --out " +
                         quoted(f / "out.csds"));
    };
    expectRefused(build("[1]", outline, median),
                  {"names.json", "一", "stroke name 1", "not a string"},
                  "a stroke name that is a number");
    expectRefused(build(R"([["横"]])", outline, median), {"names.json", "一", "stroke name 1"},
                  "a nested list");
    expectRefused(build(R"(["横"])", "[1]", median), {"一.json", "一", "stroke 1", "\"strokes\""},
                  "a stroke outline that is a number");
    expectRefused(build(R"(["横"])", outline, "[5]"), {"一.json", "一", "stroke 1", "median"},
                  "a median that is a number");
    expectRefused(build(R"(["横"])", outline, R"([[[1e300, 500], [900, 500]]])"),
                  {"一.json", "stroke 1", "out of range"}, "a median out of range");
    EXPECT_FALSE(fs::exists(f / "out.csds"));
}

// ------------------------------------------------------------------------------------------
// Fault 5: no non-finite or absurd number in a machine program.

TEST(MachinePrograms, HoldOnlyFiniteNumbersWithinTheMachinesLimits) {
    const fs::path run = modelRun("reliability-program");
    const fs::path out = run.parent_path() / "program.gcode";
    const std::string base =
        "--batch export program --run " + quoted(run) + " --class heng --out " + quoted(out);
    expectRefused(runStudio(base + " --dialect uarm --offset 1e308,1e308,1e308"),
                  {"--offset", "finite"}, "--offset 1e308");
    expectRefused(
        runStudio(base + " --dialect grbl --dip-every 1 --dip-at 10,10,0 --dip-wait 1e308"),
        {"--dip-wait", "0…600 s"}, "--dip-wait 1e308");
    expectRefused(runStudio(base + " --dialect grbl --dip-wait 2"), {"--dip-wait", "--dip-every"},
                  "--dip-wait alone");
    expectRefused(runStudio(base + " --dialect grbl --work-area -inf,-inf,-inf,inf,inf,inf"),
                  {"--work-area", "finite"}, "an infinite work area");
    expectRefused(runStudio(base + " --dialect grbl --work-area 0,0,-5,1e9,1e9,50"),
                  {"--work-area", "10000 mm"}, "a work area of 1000 km");
    expectRefused(runStudio(base + " --dialect grbl --feed 1e300"), {"--feed"}, "--feed 1e300");
    expectRefused(runStudio(base + " --dialect grbl --gap 1e308 --class na"), {"--gap"},
                  "--gap 1e308");
    EXPECT_FALSE(fs::exists(out));
    // A good one: every number finite.
    const auto good = runStudio(base + " --dialect uarm --offset 100,0,20");
    ASSERT_EQ(good.status, 0) << good.err;
    std::istringstream words(bytesOf(out));
    for (std::string word; words >> word;) {
        const std::string number = word.size() > 1 && std::isalpha(word[0]) ? word.substr(1) : word;
        for (const char* bad : {"inf", "-inf", "nan", "-nan"}) {
            EXPECT_NE(number, bad) << word;
        }
    }

    // A character box of 1 nm.
    expectRefused(runStudio("--batch write-text --models " + quoted(run) +
                            " --text 一 --size 1e-9 --program grbl --out " +
                            quoted(run.parent_path() / "text")),
                  {"--size", "at least 5 mm"}, "--size 1e-9");
}

// ------------------------------------------------------------------------------------------
// Weak spots.

TEST(WeakSpots, InvalidUtf8IsInvalidNotMissing) {
    const fs::path run = modelRun("reliability-utf8");
    for (const std::string& bad :
         {std::string("\xC0\x80"), std::string("\xE0\x80\xAF"), std::string("\xED\xA0\x80"),
          std::string("\xF4\x90\x80\x80"), std::string("\xF8\x88\x80\x80\x80")}) {
        const auto result = runStudio("--batch write-text --models " + quoted(run) + " --out " +
                                      quoted(run.parent_path() / "t") + " --text '" + bad + "'");
        expectRefused(result, {"invalid UTF-8 at byte 1"},
                      "bytes of " + std::to_string(bad.size()));
        EXPECT_FALSE(contains(result.err, "not in the dataset")) << result.err;
    }
}

TEST(WeakSpots, AHugeQuotedKeyIsCut) {
    const fs::path f = freshFolder("reliability-long-key");
    const std::string key(1 << 20, 'k');  // a megabyte (the probe's was ten)
    put(f / "config.json",
        R"({"format": "calligraphy-run-config", "version": 1, ")" + key + R"(": 1})");
    const auto result = runStudio("--batch run --config " + quoted(f / "config.json") + " --out " +
                                  quoted(f / "r"));
    expectRefused(result, {"is not a known key", "(1048576 bytes)"}, "a long key");
    EXPECT_LT(result.err.size(), 1000u);
}

TEST(WeakSpots, ALockThatIsALinkOrAFolderIsNamed) {
    const fs::path f = freshFolder("reliability-lock");
    fs::create_directories(f / "linked");
    fs::create_symlink(f / "nowhere", f / "linked" / ".calligraphy-lock");
    expectRefused(
        runStudio("--batch learn --models /nonexistent --class heng --out " + quoted(f / "linked")),
        {"a symbolic link", "not a lock file"}, "a dangling link");
    fs::create_directories(f / "folder" / ".calligraphy-lock");
    expectRefused(
        runStudio("--batch learn --models /nonexistent --class heng --out " + quoted(f / "folder")),
        {"is a folder", "not a lock file"}, "a folder");
}

TEST(WeakSpots, AnEmptyPathIsNamed) {
    const std::string heng =
        quoted(fs::path(CALLIGRAPHY_SOURCE_DIR) / "resources/trajectories/heng.json");
    expectRefused(runStudio("--batch write --trajectory " + heng + " --out ''"),
                  {"--out", "not an empty one"}, "write --out ''");
    expectRefused(runStudio("--batch learn --models '' --class heng --out x"),
                  {"--models", "not an empty one"}, "learn --models ''");
}

TEST(WeakSpots, AnUnreachableBoardIsRefusedBeforeComposing) {
    const fs::path run = modelRun("reliability-reach");
    std::string text;
    for (int i = 0; i < 2000; ++i) {
        text += "一";
    }
    const auto started = std::chrono::steady_clock::now();
    // The models are never read: the board is refused first.
    const auto result = runStudio(
        "--batch write-text --models " + quoted(run / "none") + " --text " + text +
        " --size 5 --per-line 1000 --program grbl --out " + quoted(run.parent_path() / "t"));
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    EXPECT_EQ(result.status, 2) << result.err;
    EXPECT_TRUE(contains(result.err, "character ")) << result.err;
    EXPECT_LT(seconds, 20);
    // Options that would do nothing.
    expectRefused(runStudio("--batch write-text --models " + quoted(run) +
                            " --text 一 --layout columns --out " + quoted(run.parent_path() / "t")),
                  {"--layout", "--program or --video"}, "--layout alone");
    expectRefused(runStudio("--batch write-text --models " + quoted(run) +
                            " --text 一 --dip-wait 1 --out " + quoted(run.parent_path() / "t")),
                  {"--dip-wait", "--program"}, "--dip-wait without a program");
}

TEST(WeakSpots, ScoreOnAFolderWithNoImageIsAnError) {
    const fs::path f = freshFolder("reliability-score");
    fs::create_directories(f / "empty");
    fs::create_directories(f / "loop");
    fs::create_directory_symlink(f / "loop", f / "loop" / "again");
    for (const char* folder : {"empty", "loop"}) {
        expectRefused(runStudio("--batch score --models /nonexistent --class heng --csv " +
                                quoted(f / "s.csv") + " " + quoted(f / folder)),
                      {folder, "holds no PNG or JPEG image"}, folder);
    }
    EXPECT_FALSE(fs::exists(f / "s.csv"));
}

TEST(WeakSpots, AVideoStoppedBySigtermLeavesNoHalfFile) {
    const fs::path run = modelRun("reliability-sigterm");
    const fs::path out = run.parent_path() / "long.avi";
    // A long video (every frame rendered: the camera orbits), stopped once its file exists.
    const std::string command =
        "('" + std::string(CALLIGRAPHY_STUDIO) + "' --batch export video --run " + quoted(run) +
        " --class hengzhegou --size 320x180 --fps 30 --hold 60 --orbit 90 --out " + quoted(out) +
        " & pid=$!; for i in $(seq 400); do ls " + quoted(run.parent_path()) +
        " -a | grep -q partial && break; sleep 0.05; done; kill -TERM $pid; wait $pid; "
        "echo status $?)";
    const auto result = runCommand(command);
    EXPECT_TRUE(contains(result.out, "status 130")) << result.out << result.err;
    EXPECT_TRUE(contains(result.err, "stopped by SIGINT or SIGTERM")) << result.err;
    EXPECT_TRUE(temporariesUnder(run.parent_path()).empty());
    EXPECT_FALSE(fs::exists(out));
}

}  // namespace

// ------------------------------------------------------------------------------------------
// `dataset build` writes only what its own reader takes (the same rules, strokes/
// dataset_limits.h), and takes no place that is not its to write.

namespace {

// npm data for `dataset build`: one names file and a character file per entry.
struct NpmData {
    fs::path folder;
    std::string names;  // the "names" object's members

    void character(const std::string& hanzi, const std::vector<std::string>& strokeNames,
                   const std::string& strokes, const std::string& medians) {
        std::string list;
        for (const std::string& name : strokeNames) {
            list += (list.empty() ? "\"" : ", \"") + name + "\"";
        }
        names += (names.empty() ? "\"" : ", \"") + hanzi + "\": [" + list + "]";
        put(folder / "data" / (hanzi + ".json"),
            R"({"strokes": )" + strokes + R"(, "medians": )" + medians + "}");
    }
    ct::ProcessResult build(const fs::path& out) const {
        put(folder / "names.json", R"({"names": {)" + names + "}}");
        return runStudio("--batch dataset build --hanzi-writer-data " + quoted(folder / "data") +
                         " --stroke-names " + quoted(folder / "names.json") + " --out " +
                         quoted(out));
    }
};

const std::string kMedian = R"([[[100, 500], [900, 500]]])";

ct::ProcessResult buildOneStroke(const fs::path& folder, const std::string& outline,
                                 const std::string& median = kMedian) {
    NpmData data{folder, ""};
    data.character("一", {"横"}, "[\"" + outline + "\"]", median);
    return data.build(folder / "out.csds");
}

}  // namespace

TEST(DatasetBuild, RefusesWhatItsReaderWouldRefuseNamingFileCharacterAndField) {
    const fs::path f = freshFolder("reliability-dataset-rules");
    expectRefused(buildOneStroke(f / "empty", ""),
                  {"一.json (一, stroke 1)", "outline (\"strokes\" entry) is an empty path"},
                  "an empty SVG path");
    expectRefused(buildOneStroke(f / "line", "M 100 500 L 900 500 Z"),
                  {"一.json (一, stroke 1)", "\"strokes\" entry", "encloses no area"},
                  "a zero-area outline");
    expectRefused(buildOneStroke(f / "far", "M 100 480 L 2e5 480 L 900 520 Z"),
                  {"一.json (一, stroke 1)", "\"strokes\" entry", "out of range"},
                  "an outline point out of range");
    for (const char* name : {"empty", "line", "far"}) {
        EXPECT_FALSE(fs::exists(f / name / "out.csds")) << name;
    }

    // 1,001 different stroke names over six characters of 200 strokes each (the reader holds
    // at most 1,000 names).
    NpmData many{f / "many", ""};
    const std::string hanzi[] = {"一", "二", "三", "四", "五", "六"};
    std::string strokes = "[", medians = "[";
    for (int s = 0; s < 200; ++s) {
        strokes += std::string(s ? ", " : "") + "\"M 100 480 L 900 480 L 900 520 L 100 520 Z\"";
        medians += std::string(s ? ", " : "") + "[[100, 500], [900, 500]]";
    }
    strokes += "]";
    medians += "]";
    for (int c = 0; c < 6; ++c) {
        std::vector<std::string> names;
        for (int s = 0; s < 200 && c * 200 + s < 1001; ++s) {
            names.push_back("name" + std::to_string(c * 200 + s));
        }
        while (names.size() < 200) {
            names.push_back("name0");
        }
        many.character(hanzi[c], names, strokes, medians);
    }
    expectRefused(many.build(f / "many" / "out.csds"),
                  {"names.json", "1001 different stroke names", "1000"}, "1,001 stroke names");

    // A good one is written, and its reader takes it.
    const auto good = buildOneStroke(f / "good", "M 100 480 L 900 480 L 900 520 L 100 520 Z");
    ASSERT_EQ(good.status, 0) << good.err;
    const auto info =
        runStudio("--batch dataset info --dataset " + quoted(f / "good" / "out.csds"));
    EXPECT_EQ(info.status, 0) << info.err;
}

TEST(DatasetBuild, RefusesAnOutputPlaceNotItsToWriteBeforeAnyWork) {
    const fs::path f = freshFolder("reliability-dataset-out");
    // The npm data are missing: a refusal naming --out comes before any is read.
    const auto build = [&](const fs::path& out) {
        return runStudio("--batch dataset build --hanzi-writer-data " + quoted(f / "no-data") +
                         " --stroke-names " + quoted(f / "no-names.json") + " --out " +
                         quoted(out));
    };
    put(f / "notes.txt", "my notes");
    expectRefused(build(f / "notes.txt"),
                  {"dataset build --out", "notes.txt", "not a dataset file", "not replaced"},
                  "a user's file");
    EXPECT_EQ(bytesOf(f / "notes.txt"), "my notes");
    put(f / "mine" / "a.txt", "mine");
    expectRefused(build(f / "mine"), {"dataset build --out", "mine"}, "a folder with content");
    EXPECT_EQ(bytesOf(f / "mine" / "a.txt"), "mine");
    expectRefused(build("/proc/x.csds"), {"dataset build --out", "/proc"}, "a place with no room");
    // An earlier dataset there is the project's: past the check, to the missing data.
    const auto earlier = runStudio(
        "--batch dataset build --hanzi-writer-data " + quoted(f / "no-data") + " --stroke-names " +
        quoted(f / "no-names.json") + " --out " + quoted(f / "earlier.csds"));
    EXPECT_TRUE(contains(earlier.err, "no-names.json")) << earlier.err;

    // `dataset export` writes throughout its folder: a user's folder is refused before any
    // image is rendered.
    expectRefused(runStudio("--batch dataset export --class heng --out " + quoted(f / "mine")),
                  {"dataset export --out", "mine", "not an earlier export", "nothing there"},
                  "export into a user's folder");
    EXPECT_EQ(fs::directory_iterator(f / "mine")->path().filename(), "a.txt");
}

TEST(ReadOnlyPlace, DatasetBuildIsRefusedBeforeAnyWork) {
    SmallDisk disk("reliability-read-only-dataset", "size=1m");
    if (!disk.mounted()) {
        GTEST_SKIP() << disk.reason();
    }
    ASSERT_EQ(::mount("tmpfs", disk.folder().c_str(), "tmpfs", MS_REMOUNT | MS_RDONLY, "size=1m"),
              0)
        << std::strerror(errno);
    expectRefused(runStudio("--batch dataset build --hanzi-writer-data /nonexistent "
                            "--stroke-names /nonexistent.json --out " +
                            quoted(disk.folder() / "out.csds")),
                  {"dataset build --out", "Read-only file system"}, "a read-only place");
}

// Images refused from their header, through the real binary (the files are the fuzz
// regressions of the image loader, tests/io/image_header_test makes them).
TEST(Images, AreRefusedFromTheirHeaderNamingTheLimit) {
    const fs::path f = freshFolder("reliability-images");
    const fs::path crafted =
        fs::path(CALLIGRAPHY_SOURCE_DIR) / "tests/fuzz/regressions/image_import";
    const auto measure = [&](const char* name) {
        return runStudio("--batch calibrate measure --out " + quoted(f / "brush.json") +
                         " --photo " + quoted(crafted / name));
    };
    expectRefused(measure("rgba16-over-decoded-limit.png"),
                  {"6320×6320 pixels with 4 channels of 16 bits", "more than the 160 MB"},
                  "a 16-bit RGBA image");
    expectRefused(measure("thin-1x40000000.png"), {"too long and thin", "65535"}, "1 × 40,000,000");
    expectRefused(measure("tiff-134-bytes-claiming-40mp.tiff"),
                  {"truncated or corrupt TIFF", "its strips hold 12 bytes"}, "a forged TIFF");
    EXPECT_FALSE(fs::exists(f / "brush.json"));
}
