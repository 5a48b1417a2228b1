// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/atomic_file.h"
#include "core/errors.h"
#include "core/folder_lock.h"
#include "support/dead_process.h"
#include "support/test_files.h"

using namespace calligraphy;
using calligraphy::testing::contains;
using calligraphy::testing::deadProcessId;
using calligraphy::testing::errorMessage;
namespace fs = std::filesystem;

namespace {

void writeLock(const fs::path& folder, const std::string& content) {
    std::ofstream(folder / kFolderLockName) << content;
}

}  // namespace

TEST(FolderLock, ASecondWriterIsRefusedNamingTheFirst) {
    const fs::path folder = calligraphy::testing::freshFolder("folder-lock-held");
    {
        const FolderLock first(folder, "run folder");
        EXPECT_TRUE(fs::exists(folder / kFolderLockName));
        const std::string message =
            errorMessage<InputError>([&] { FolderLock second(folder, "run folder"); });
        EXPECT_TRUE(contains(message, "is in use by process " + std::to_string(::getpid()) +
                                          " on " + lockHostName()))
            << message;
    }
    EXPECT_FALSE(fs::exists(folder / kFolderLockName)) << "released on destruction";
    EXPECT_NO_THROW(FolderLock again(folder, "run folder"));
}

TEST(FolderLock, AStaleLockOfThisHostIsRecoveredAnotherHostsIsNot) {
    const fs::path folder = calligraphy::testing::freshFolder("folder-lock-stale");
    writeLock(folder, std::to_string(deadProcessId()) + " " + lockHostName() + "\n");
    EXPECT_NO_THROW(FolderLock recovered(folder, "run folder"));
    writeLock(folder, "1 some-other-host\n");
    EXPECT_TRUE(contains(errorMessage<InputError>([&] { FolderLock l(folder, "run folder"); }),
                         "on some-other-host"));
}

TEST(FolderLock, AFileIsNotAFolder) {
    const fs::path folder = calligraphy::testing::freshFolder("folder-lock-file");
    writeFileAtomically(folder / "file", std::string_view("x"));
    EXPECT_TRUE(
        contains(errorMessage<InputError>([&] { FolderLock l(folder / "file", "project folder"); }),
                 "exists and is not a folder"));
}

TEST(StaleTemporaries, OnlyThoseOfDeadProcessesGo) {
    const fs::path folder = calligraphy::testing::freshFolder("stale-temporaries");
    const std::string dead = std::to_string(deadProcessId());
    const std::string live = std::to_string(::getpid());
    fs::create_directories(folder / "heng");
    for (const std::string& name :
         {"heng/checkpoint.tmp-" + dead + "-42", "heng/.writing.partial-" + dead + ".mp4",
          "heng/checkpoint.tmp-" + live + "-42", "heng/.writing.partial-" + live + ".avi",
          std::string("heng/notes.tmp-x-1"), std::string("heng/history.csv")}) {
        std::ofstream(folder / name) << "x";
    }
    EXPECT_EQ(removeStaleTemporaries(folder), 2);
    EXPECT_FALSE(fs::exists(folder / ("heng/checkpoint.tmp-" + dead + "-42")));
    EXPECT_TRUE(fs::exists(folder / ("heng/checkpoint.tmp-" + live + "-42")));
    EXPECT_TRUE(fs::exists(folder / ("heng/.writing.partial-" + live + ".avi")));
    EXPECT_TRUE(fs::exists(folder / "heng/notes.tmp-x-1"));
    EXPECT_TRUE(fs::exists(folder / "heng/history.csv"));
}

TEST(AtomicFile, NeverReplacesALinkOrADevice) {
    const fs::path folder = calligraphy::testing::freshFolder("atomic-file-targets");
    fs::create_symlink("target.txt", folder / "link.txt");
    writeFileAtomically(folder / "link.txt", std::string_view("through"));
    EXPECT_TRUE(fs::is_symlink(fs::symlink_status(folder / "link.txt")));
    std::ifstream target(folder / "target.txt");
    std::string text;
    target >> text;
    EXPECT_EQ(text, "through");
    writeFileAtomically("/dev/null", std::string_view("gone"));
    EXPECT_TRUE(fs::is_character_file("/dev/null"));
    EXPECT_TRUE(contains(
        errorMessage<InputError>([&] { writeFileAtomically(folder, std::string_view("x")); }),
        "is a folder"));
}
