// SPDX-License-Identifier: Apache-2.0
// The bad-input table (docs/reliability.md): every row is something a user can feed the batch
// command line — corrupt, hostile, too large, in the wrong place — and must give exit status 2 with
// one message naming the thing, never a crash, exit 1, a hang or a lost file. Runs under
// ASan + UBSan in CI too (label e2e). Then the output-safety cases: device files and links are
// never replaced, a folder of the user's is never emptied, locks and stale temporaries.

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "core/folder_lock.h"
#include "strokes/dataset_file.h"
#include "support/dead_process.h"
#include "support/run_studio.h"
#include "support/test_files.h"

using calligraphy::testing::contains;
using calligraphy::testing::deadProcessId;
using calligraphy::testing::quoted;
using calligraphy::testing::runStudio;
namespace fs = std::filesystem;

namespace {

const fs::path& folder() {
    static const fs::path path = calligraphy::testing::freshFolder("bad-input-table");
    return path;
}

fs::path put(const std::string& name, const std::string& content) {
    const fs::path path = folder() / name;
    fs::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary) << content;
    return path;
}

std::vector<std::uint8_t> bytesOf(const fs::path& path) {
    std::ifstream stream(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(stream), std::istreambuf_iterator<char>()};
}

void writeBytes(const fs::path& path, const std::vector<std::uint8_t>& bytes) {
    fs::create_directories(path.parent_path());
    std::ofstream(path, std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()),
               static_cast<std::streamsize>(bytes.size()));
}

std::string q(const fs::path& path) {
    return quoted(path);
}

// One small evaluator for the suite (hengxiegou: the smallest class), trained once.
const fs::path& models() {
    static const fs::path path = [] {
        const fs::path models = folder() / "models";
        const auto result =
            runStudio("--batch train-evaluator --class hengxiegou --epochs 1 --out " + q(models));
        EXPECT_EQ(result.status, 0) << result.err;
        const auto classifier = runStudio(
            "--batch train-classifier --per-type 10 --fakes 60 --epochs 1 --out " + q(models));
        EXPECT_EQ(classifier.status, 0) << classifier.err;
        return models;
    }();
    return path;
}

const std::string kTinyLearn =
    " --class hengxiegou --generations 4 --population 4 --samples 1 --seed 2";

// A real checkpoint of a stopped tiny run.
const std::vector<std::uint8_t>& realCheckpoint() {
    static const std::vector<std::uint8_t> bytes = [] {
        const fs::path run = folder() / "stopped-run";
        const auto result = runStudio("--batch learn --models " + q(models()) + " --out " + q(run) +
                                      kTinyLearn + " --stop-after 2");
        EXPECT_EQ(result.status, 0) << result.err;
        return bytesOf(run / "hengxiegou" / "checkpoint");
    }();
    return bytes;
}

// A run folder holding a given checkpoint, for `learn --resume`.
std::string resumeWith(const std::string& name, const std::vector<std::uint8_t>& checkpoint) {
    const fs::path run = folder() / name;
    writeBytes(run / "hengxiegou" / "checkpoint", checkpoint);
    return "--batch learn --resume --models " + q(models()) + " --out " + q(run) + kTinyLearn;
}

// A PNG header claiming WIDTH×HEIGHT, with no pixels: what a 397 KB 20000×20000 PNG says first.
std::string pngClaiming(std::uint32_t width, std::uint32_t height) {
    std::string png = "\x89PNG\r\n\x1a\n";
    const auto be32 = [](std::uint32_t v) {
        return std::string{static_cast<char>(v >> 24), static_cast<char>(v >> 16),
                           static_cast<char>(v >> 8), static_cast<char>(v)};
    };
    png += be32(13) + "IHDR" + be32(width) + be32(height) + std::string("\x08\x00\x00\x00\x00", 5) +
           be32(0);
    png += be32(0) + "IEND" + be32(0xAE426082u);
    return png;
}

std::string realJpeg() {
    const cv::Mat photo =
        cv::imread(std::string(CALLIGRAPHY_SOURCE_DIR) + "/tests/robot/golden/na-simulated.png",
                   cv::IMREAD_COLOR);
    std::vector<std::uint8_t> jpeg;
    EXPECT_TRUE(cv::imencode(".jpg", photo, jpeg));
    return std::string(jpeg.begin(), jpeg.end());
}

std::string nested(int depth) {
    return std::string(static_cast<std::size_t>(depth), '[') +
           std::string(static_cast<std::size_t>(depth), ']');
}

const std::string kConfigHead = R"({"format": "calligraphy-run-config", "version": 1, )";
const std::string kTrajectoryHead = R"({"format": "calligraphy-trajectory", "version": 1, )";
const std::string kBrushHead = R"({"format": "calligraphy-brush-profile", "version": 1, )";

// A dataset file whose hengxiegou strokes are all unclassified (a valid file: its CRC is right).
fs::path datasetWithoutHengxiegou() {
    const auto& full = calligraphy::defaultDataset();
    std::vector<calligraphy::CharacterRecord> characters = full.characters();
    for (auto& character : characters) {
        for (auto& stroke : character.strokes) {
            if (stroke.stroke == calligraphy::StrokeClass::HengXieGou) {
                stroke.stroke.reset();
            }
        }
    }
    const fs::path path = folder() / "no-hengxiegou.csds";
    calligraphy::saveDatasetFile(
        calligraphy::StrokeDataset(full.provenance(), full.strokeNames(), characters), path);
    return path;
}

struct Row {
    std::string arguments;
    std::vector<std::string> said;  ///< each must appear in stderr
};

}  // namespace

TEST(BadInputTable, EveryRowExitsTwoNamingTheThing) {
    const fs::path f = folder();
    const std::string m = q(models());
    const fs::path image = put("stroke.png", "");
    fs::copy_file(std::string(CALLIGRAPHY_SOURCE_DIR) + "/tests/robot/golden/na-simulated.png",
                  image, fs::copy_options::overwrite_existing);
    const std::string score =
        "--batch score --models " + m + " --class hengxiegou --csv " + q(f / "scores.csv") + " ";
    const std::string out = " --out " + q(f / "written.png");
    const std::string heng =
        q(fs::path(CALLIGRAPHY_SOURCE_DIR) / "resources/trajectories/heng.json");
    fs::create_directories(f / "a-folder.json");
    fs::create_directories(f / "folder-out");
    const std::string jpeg = realJpeg();

    // Checkpoints: flipped, cut, and of the first format.
    std::vector<std::uint8_t> flipped = realCheckpoint();
    flipped[flipped.size() - 7] ^= 0x40;
    std::vector<std::uint8_t> cut(realCheckpoint().begin(), realCheckpoint().end() - 100);
    std::vector<std::uint8_t> old = {'C', 'S', 'L', 'E', 'A', 'R', 'N', '\n', 1, 0, 0, 0, 0, 0};

    // A model.json of a run with a number no double holds.
    put("overflow-run/heng/model.json",
        R"({"format": "calligraphy-trajectory-model", "version": 1, "class": "heng", "fitness": 1e999})");
    // A renamed evaluator, a corrupt one.
    fs::create_directories(f / "renamed");
    fs::copy_file(models() / "hengxiegou.cae", f / "renamed" / "heng.cae",
                  fs::copy_options::overwrite_existing);
    put("corrupt-models/hengxiegou.cae", "CSCAE\r\n\x1a garbage");
    // Folders that must not be written: a file, a folder of the user's, a locked one.
    put("a-file", "precious");
    put("users-folder/renders/mine.png", "mine");
    put("users-folder/figures/mine.svg", "mine");
    fs::create_directories(f / "locked-run");
    put("locked-run/.calligraphy-lock",
        std::to_string(::getpid()) + " " + calligraphy::lockHostName() + "\n");
    const fs::path emptyClass = datasetWithoutHengxiegou();
    std::vector<std::uint8_t> dataset =
        bytesOf(fs::path(CALLIGRAPHY_SOURCE_DIR) / "resources/dataset/strokes.csds");
    dataset[dataset.size() / 2] ^= 1;
    writeBytes(f / "flipped.csds", dataset);

    const std::vector<Row> rows{
        // The command line itself.
        {"--batch", {"Usage", "--batch needs a COMMAND"}},
        {"--batch frobnicate", {"unknown batch command 'frobnicate'"}},
        {"--batch learn stray --models " + m + " --class hengxiegou --out " + q(f / "r"),
         {"learn: unexpected argument 'stray'"}},
        {"--batch dataset info extra", {"dataset info: unexpected argument 'extra'"}},
        {"--batch write --trajectory " + heng + out + " leftover",
         {"unexpected argument 'leftover'"}},
        {"--batch learn --models " + m + " --class bogus --out " + q(f / "r"),
         {"unknown stroke class or type 'bogus'"}},
        {"--batch learn --models " + m + " --class hengxiegou --generations 0 --out " + q(f / "r"),
         {"--generations"}},
        {"--batch learn --models " + m + " --class hengxiegou --population 3 --out " + q(f / "r"),
         {"--population"}},
        {"--batch train-evaluator --class heng --epochs 0 --out " + q(f / "m"), {"--epochs"}},
        {"--batch run --config " + q(put("c.json", kConfigHead + "\"seed\": 1}")) +
             " --preset quick --out " + q(f / "r"),
         {"not both"}},
        {"--batch run --preset bogus --out " + q(f / "r"), {"bogus"}},
        {"--batch write --writer bogus --trajectory " + heng + out, {"bogus"}},
        {"--batch write --order bogus --trajectory " + heng + out, {"bogus"}},
        {score.substr(0, score.find(" --csv")) + " " + q(image), {"--csv"}},
        // JSON: numbers too large, nesting too deep, folders, wrong shapes.
        {"--batch run --out " + q(f / "r") + " --config " +
             q(put("overflow.json", kConfigHead + "\"seed\": 1e999}")),
         {"overflow.json", "not valid JSON", "1e999"}},
        {"--batch run --out " + q(f / "r") + " --config " +
             q(put("deep.json", kConfigHead + "\"description\": " + nested(100000) + "}")),
         {"deep.json", "nested more than 64 levels"}},
        {"--batch run --out " + q(f / "r") + " --config " + q(f / "a-folder.json"),
         {"a-folder.json: is a folder, not a file"}},
        {"--batch run --out " + q(f / "r") + " --config " + q(f / "missing.json"),
         {"missing.json: no such file"}},
        {"--batch run --out " + q(f / "r") + " --config " +
             q(put("colour.json", kConfigHead + "\"colour\": 1}")),
         {"colour.json", "colour"}},
        {"--batch run --out " + q(f / "r") + " --config " + q(put("array.json", "[1, 2]")),
         {"array.json", "must be a JSON object"}},
        {"--batch run --out " + q(f / "r") + " --config " +
             q(put("negative-seed.json", kConfigHead + "\"seed\": -1}")),
         {"negative-seed.json", "seed"}},
        {"--batch write" + out + " --trajectory " +
             q(put("t-overflow.json",
                   kTrajectoryHead + R"("points": [[0.1, 1e999, 1], [0.5, 0.5, 1]]})")),
         {"t-overflow.json", "not valid JSON", "1e999"}},
        {"--batch write" + out + " --trajectory " +
             q(put("t-deep.json", kTrajectoryHead + "\"points\": " + nested(5000) + "}")),
         {"t-deep.json", "nested more than 64 levels"}},
        {"--batch write" + out + " --trajectory " + q(f / "a-folder.json"),
         {"a-folder.json: is a folder, not a file"}},
        {"--batch write" + out + " --trajectory " +
             q(put("t-null.json",
                   kTrajectoryHead + R"("points": [[0.1, 0.5, 1], [0.5, null, 2]]})")),
         {"t-null.json", "point 2"}},
        {"--batch write" + out + " --trajectory " +
             q(put("t-v2.json",
                   R"({"format": "calligraphy-trajectory", "version": 2, "points": []})")),
         {"t-v2.json", "version"}},
        // Found by fuzzing: a "format" that is not a string escaped as an internal error.
        {"--batch write" + out + " --trajectory " + q(put("t-format.json", R"({"format": 1})")),
         {"t-format.json", "not a trajectory file"}},
        {"--batch write" + out + " --trajectory " + heng + " --brush " +
             q(put("b-format.json", R"({"format": [1], "version": 1})")),
         {"b-format.json", "not a brush profile"}},
        {"--batch write" + out + " --trajectory " + heng + " --brush " +
             q(put("b-overflow.json", kBrushHead + R"("k": 1e999, "e": 1})")),
         {"b-overflow.json", "1e999"}},
        {"--batch write" + out + " --trajectory " + heng + " --brush " + q(f / "a-folder.json"),
         {"a-folder.json: is a folder, not a file"}},
        {"--batch write" + out + " --trajectory " + heng + " --brush " +
             q(put("b-negative.json", kBrushHead + R"("k": 0.5, "e": -1})")),
         {"b-negative.json"}},
        {"--batch export trajectory --run " + q(f / "overflow-run") + " --class heng --out " +
             q(f / "t.csv"),
         {"model.json", "1e999"}},
        // Images: too large (from the header), truncated, empty, not images.
        {score + q(put("big.png", pngClaiming(20000, 20000))),
         {"big.png", "20000×20000", "megapixels"}},
        {score + q(put("cut.jpg", jpeg.substr(0, jpeg.size() / 2))),
         {"cut.jpg", "truncated or corrupt JPEG"}},
        {score + q(put("cut.png", pngClaiming(64, 64).substr(0, 40))),
         {"cut.png", "truncated or corrupt PNG"}},
        {score + q(put("zero.png", pngClaiming(0, 64))), {"zero.png", "holds no image"}},
        {score + q(put("empty.png", "")), {"empty.png", "empty"}},
        {score + q(put("text.png", "just some words")), {"text.png", "not an image"}},
        // A format OpenCV's Debian build decodes and the studio does not: GDCM aborted on it.
        {score + q(put("scan.dcm", std::string(128, '\0') + "DICM")),
         {"scan.dcm", "not an image this studio reads", "PNG, JPEG, BMP, TIFF or PNM"}},
        {"--batch calibrate measure --out " + q(f / "brush.json") + " --photo " + q(f / "scan.dcm"),
         {"scan.dcm", "not an image this studio reads"}},
        {score + q(put("huge.pgm", "P5 100000 100000 255\n")),
         {"huge.pgm", "PNM of 100000×100000 = 10000 megapixels"}},
        {"--batch calibrate measure --out " + q(f / "brush.json") + " --photo " + q(f / "big.png"),
         {"big.png", "megapixels"}},
        {"--batch calibrate measure --out " + q(f / "brush.json") + " --photo " +
             q(put("small.jpg", jpeg.substr(0, 200) + std::string("\xff\xd9", 2))),
         {"small.jpg"}},
        // Evaluators: renamed, corrupt, missing.
        {"--batch score --models " + q(f / "renamed") + " --class heng --csv " + q(f / "s.csv") +
             " " + q(image),
         {"heng.cae", "holds the evaluator of class 'hengxiegou', not 'heng'"}},
        {"--batch score --models " + q(f / "corrupt-models") + " --class hengxiegou --csv " +
             q(f / "s.csv") + " " + q(image),
         {"hengxiegou.cae"}},
        {"--batch score --models /nonexistent --class heng --csv " + q(f / "s.csv") + " " +
             q(image),
         {"/nonexistent"}},
        // Checkpoints: damaged, cut, of the old format.
        {resumeWith("flipped-run", flipped), {"checkpoint", "checksum mismatch"}},
        {resumeWith("cut-run", cut), {"checkpoint", "truncated"}},
        {resumeWith("old-run", old), {"checkpoint", "format version 1"}},
        // Datasets: a class with no strokes, a damaged file, a folder.
        {"--batch dataset export --class hengxiegou --dataset " + q(emptyClass) + " --out " +
             q(f / "export"),
         {"no-hengxiegou.csds", "no training strokes of class 'hengxiegou'"}},
        {"--batch evaluate --models " + m + " --class hengxiegou --dataset " + q(emptyClass) +
             " --out " + q(f / "evaluate"),
         {"no-hengxiegou.csds", "class 'hengxiegou'"}},
        {"--batch train-evaluator --class hengxiegou --dataset " + q(emptyClass) + " --out " +
             q(f / "m"),
         {"no-hengxiegou.csds", "class 'hengxiegou'"}},
        {"--batch dataset info --dataset " + q(f / "flipped.csds"), {"flipped.csds", "checksum"}},
        {"--batch dataset info --dataset " + q(f / "a-folder.json"), {"a-folder.json"}},
        // Memory a setting needs.
        {"--batch learn --models " + m + " --out " + q(f / "r") +
             " --class hengxiegou --population 100000 --samples 1000",
         {"Np = 100000 and l = 1000 needs about", "TiB", "--population"}},
        // Outputs that are not ours to replace.
        {"--batch run --out " + q(f / "a-file"), {"a-file", "exists and is not a folder"}},
        {"--batch learn --models " + m + kTinyLearn + " --out " + q(f / "a-file"),
         {"a-file", "exists and is not a folder"}},
        {"--batch run --out " + q(f / "users-folder"),
         {"users-folder", "not a run folder", "nothing there is touched"}},
        {"--batch write --trajectory " + heng + " --out " + q(f / "folder-out"),
         {"folder-out: is a folder"}},
        // A folder another writer holds.
        {"--batch learn --models " + m + kTinyLearn + " --out " + q(f / "locked-run"),
         {"locked-run is in use by process " + std::to_string(::getpid())}},
    };
    ASSERT_GE(rows.size(), 40u);
    for (const Row& row : rows) {
        const auto result = runStudio(row.arguments);
        EXPECT_EQ(result.status, 2) << row.arguments.substr(0, 300) << "\nsaid: " << result.err;
        for (const std::string& part : row.said) {
            EXPECT_TRUE(contains(result.err, part))
                << row.arguments.substr(0, 300) << "\nwanted: " << part << "\nsaid: " << result.err;
        }
    }
    // Nothing of the user's was touched.
    EXPECT_TRUE(fs::exists(f / "users-folder/renders/mine.png"));
    EXPECT_TRUE(fs::exists(f / "users-folder/figures/mine.svg"));
    EXPECT_EQ(bytesOf(f / "a-file").size(), 8u);
    EXPECT_TRUE(fs::exists(f / "locked-run/.calligraphy-lock"));
}

TEST(OutputSafety, ADeviceIsWrittenToAndALinkIsFollowedNeverReplaced) {
    const fs::path f = calligraphy::testing::freshFolder("output-safety");
    const std::string heng =
        q(fs::path(CALLIGRAPHY_SOURCE_DIR) / "resources/trajectories/heng.json");
    fs::create_directories(f / "pictures");
    fs::create_symlink(f / "pictures" / "real.png", f / "link.png");  // dangling until written
    const auto linked =
        runStudio("--batch write --trajectory " + heng + " --out " + q(f / "link.png"));
    ASSERT_EQ(linked.status, 0) << linked.err;
    EXPECT_TRUE(fs::is_symlink(fs::symlink_status(f / "link.png")));
    EXPECT_TRUE(fs::is_regular_file(f / "pictures" / "real.png"));

    const auto device = runStudio("--batch write --trajectory " + heng + " --out /dev/null");
    EXPECT_EQ(device.status, 0) << device.err;
    struct stat info {};
    ASSERT_EQ(::stat("/dev/null", &info), 0);
    EXPECT_TRUE(S_ISCHR(info.st_mode)) << "/dev/null was replaced";
}

TEST(OutputSafety, AStaleLockAndStaleTemporariesAreCleanedWhenARunFolderIsOpened) {
    const fs::path run = folder() / "stale-run";
    fs::remove_all(run);
    const long dead = deadProcessId();
    put("stale-run/.calligraphy-lock", std::to_string(dead) + " " + calligraphy::lockHostName());
    put("stale-run/hengxiegou/checkpoint.tmp-" + std::to_string(dead) + "-12345", "half");
    put("stale-run/hengxiegou/.writing.partial-" + std::to_string(dead) + ".mp4", "half");
    const fs::path live =
        put("stale-run/hengxiegou/history.csv.tmp-" + std::to_string(::getpid()) + "-1", "");
    const auto result =
        runStudio("--batch learn --models " + q(models()) + " --out " + q(run) + kTinyLearn);
    ASSERT_EQ(result.status, 0) << result.err;
    EXPECT_FALSE(fs::exists(run / ".calligraphy-lock")) << "the lock outlived its run";
    EXPECT_FALSE(
        fs::exists(run / "hengxiegou" / ("checkpoint.tmp-" + std::to_string(dead) + "-12345")));
    EXPECT_FALSE(
        fs::exists(run / "hengxiegou" / (".writing.partial-" + std::to_string(dead) + ".mp4")));
    EXPECT_TRUE(fs::exists(live)) << "a live process's temporary was removed";
    EXPECT_TRUE(fs::exists(run / "hengxiegou" / "model.json"));
}

TEST(OutputSafety, ADatasetWithoutProvenanceTrains) {
    const auto& full = calligraphy::defaultDataset();
    const fs::path path = folder() / "no-provenance.csds";
    calligraphy::saveDatasetFile(
        calligraphy::StrokeDataset({}, full.strokeNames(), full.characters()), path);
    const auto result =
        runStudio("--batch train-evaluator --class hengxiegou --epochs 1 --dataset " + q(path) +
                  " --out " + q(folder() / "no-provenance-models"));
    EXPECT_EQ(result.status, 0) << result.err;
    EXPECT_TRUE(fs::exists(folder() / "no-provenance-models" / "hengxiegou.cae"));
}
