// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "support/run_studio.h"
#include "support/test_files.h"

using calligraphy::testing::freshFolder;
using calligraphy::testing::runStudio;
namespace fs = std::filesystem;

namespace {

std::size_t countFiles(const fs::path& folder, const std::string& extension) {
    std::size_t count = 0;
    for (const auto& entry : fs::recursive_directory_iterator(folder)) {
        count += entry.path().extension() == extension;
    }
    return count;
}

}  // namespace

TEST(BatchCli, VersionAndHelpNeedNoDisplay) {
    const auto version = runStudio("--version");
    EXPECT_EQ(version.status, 0);
    EXPECT_EQ(version.out.rfind("calligraphy-studio ", 0), 0u) << version.out;
    const auto overview = runStudio("--batch --help");
    EXPECT_EQ(overview.status, 0);
    EXPECT_NE(overview.out.find("dataset info"), std::string::npos);
    EXPECT_NE(overview.out.find("Exit status"), std::string::npos);
    const auto help = runStudio("--batch dataset export --help");
    EXPECT_EQ(help.status, 0);
    EXPECT_NE(help.out.find("--out DIR"), std::string::npos) << help.out;
}

TEST(BatchCli, DatasetInfoListsNineClassesOfFiveHundredTrainingImages) {
    const auto result = runStudio("--batch dataset info --json");
    ASSERT_EQ(result.status, 0) << result.err;
    const auto report = nlohmann::json::parse(result.out);
    ASSERT_EQ(report["classes"].size(), 9u);
    for (const auto& entry : report["classes"]) {
        EXPECT_EQ(entry["train"]["images"], 500) << entry["id"];
        EXPECT_EQ(entry["train"]["real"].get<int>() + entry["train"]["augmented"].get<int>(), 500);
        EXPECT_GT(entry["test"]["images"].get<int>(), 20) << entry["id"];
        EXPECT_LE(entry["test"]["images"].get<int>(), 100) << entry["id"];
    }
    EXPECT_EQ(report["classes"][0]["id"], "heng");
    EXPECT_EQ(report["provenance"]["npm:cnchar-order"], "3.2.6");

    const auto table = runStudio("--batch dataset info");
    ASSERT_EQ(table.status, 0);
    EXPECT_NE(table.out.find("hengxiegou"), std::string::npos);
    EXPECT_NE(table.out.find("横斜钩"), std::string::npos);
}

TEST(BatchCli, DatasetExportWritesEveryImageOfAClass) {
    const fs::path out = freshFolder("dataset-export");
    const auto result =
        runStudio("--batch dataset export --class hengxiegou --out '" + out.string() + "'");
    ASSERT_EQ(result.status, 0) << result.err;
    EXPECT_TRUE(fs::exists(out / "hengxiegou" / "train" / "0000.png"));
    EXPECT_TRUE(fs::exists(out / "hengxiegou" / "train" / "0499.png"));
    EXPECT_FALSE(fs::exists(out / "hengxiegou" / "train" / "0500.png"));
    EXPECT_TRUE(fs::exists(out / "hengxiegou" / "test" / "0028.png"));
    EXPECT_TRUE(fs::exists(out / "hengxiegou" / "train-sheet.png"));
    EXPECT_EQ(countFiles(out / "hengxiegou" / "train", ".png"), 500u);
    EXPECT_FALSE(fs::exists(out / "heng"));
    std::ifstream index(out / "index.csv");
    std::size_t lines = 0, augmented = 0;
    for (std::string line; std::getline(index, line); ++lines) {
        // class,split,file,character,stroke,augmented,…
        std::vector<std::string> fields;
        std::stringstream stream(line);
        for (std::string field; std::getline(stream, field, ',');) {
            fields.push_back(field);
        }
        ASSERT_EQ(fields.size(), 11u) << line;
        augmented += fields[1] == "train" && fields[5] == "1";
    }
    EXPECT_EQ(lines, 1u + 500u + 29u);
    EXPECT_EQ(augmented, 355u);
    fs::remove_all(out);
}

TEST(BatchCli, BadInputExitsWithStatusTwoAndOneLineReason) {
    const fs::path folder = freshFolder("bad-input");
    std::ofstream(folder / "corrupt.csds") << "CSDSET\r\nnot really";
    const std::vector<std::pair<std::string, std::string>> cases{
        {"--batch", "Usage"},
        {"--batch frobnicate", "unknown batch command 'frobnicate'"},
        {"--batch dataset info --colour", "unknown option --colour"},
        {"--batch dataset export", "missing required option --out"},
        {"--batch dataset export --out x --class bogus", "unknown stroke class or type 'bogus'"},
        {"--batch dataset info --dataset '" + (folder / "corrupt.csds").string() + "'",
         "corrupt.csds"},
        {"--batch dataset info --dataset /nonexistent.csds", "/nonexistent.csds: no such file"},
    };
    for (const auto& [arguments, reason] : cases) {
        const auto result = runStudio(arguments);
        EXPECT_EQ(result.status, 2) << arguments;
        EXPECT_NE((result.err + result.out).find(reason), std::string::npos)
            << arguments << " said: " << result.err;
        if (arguments != "--batch") {
            EXPECT_EQ(std::count(result.err.begin(), result.err.end(), '\n'), 1) << result.err;
        }
    }
    fs::remove_all(folder);
}

TEST(BatchCli, ExportOverAFileFailsCleanlyAndKeepsTheFile) {
    const fs::path folder = freshFolder("blocked");
    std::ofstream(folder / "taken") << "precious";
    const auto result = runStudio("--batch dataset export --class hengxiegou --out '" +
                                  (folder / "taken").string() + "'");
    EXPECT_EQ(result.status, 2) << result.err;
    std::ifstream kept(folder / "taken");
    std::string content;
    kept >> content;
    EXPECT_EQ(content, "precious");
    fs::remove_all(folder);
}
