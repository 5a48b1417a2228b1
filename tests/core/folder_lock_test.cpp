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

// Only a regular file is a lock; a link or a folder of that name is named, not taken
// for a writer that is "claiming" the folder for ever.
TEST(FolderLock, ALinkOrAFolderInTheLocksPlaceIsNamed) {
    const fs::path folder = calligraphy::testing::freshFolder("folder-lock-odd");
    fs::create_directories(folder / "linked");
    fs::create_symlink(folder / "nowhere", folder / "linked" / kFolderLockName);
    EXPECT_TRUE(contains(
        errorMessage<InputError>([&] { FolderLock lock(folder / "linked", "run folder"); }),
        "is a symbolic link, not a lock file"));
    fs::create_directories(folder / "held" / kFolderLockName);
    EXPECT_TRUE(
        contains(errorMessage<InputError>([&] { FolderLock lock(folder / "held", "run folder"); }),
                 "is a folder, not a lock file"));
}

TEST(RunFolderMark, IsWrittenAndReadBackAndAnythingElseIsRefused) {
    const fs::path folder = calligraphy::testing::freshFolder("run-folder-mark");
    EXPECT_FALSE(readRunFolderMark(folder));
    writeRunFolderMark(folder, "learn");
    EXPECT_EQ(readRunFolderMark(folder).value_or(""), "learn");
    std::ofstream(folder / kRunFolderMarkName) << "something of the user's\n";
    EXPECT_TRUE(contains(errorMessage<InputError>([&] { readRunFolderMark(folder); }),
                         "is not a run-folder mark"));
    std::ofstream(folder / kRunFolderMarkName) << "calligraphy-studio run folder 7\nkind run\n";
    EXPECT_TRUE(
        contains(errorMessage<InputError>([&] { readRunFolderMark(folder); }), "newer version"));
    EXPECT_TRUE(isWriterTemporaryName("history.csv.tmp-12-34"));
    EXPECT_TRUE(isWriterTemporaryName(".writing.partial-12.mp4"));
    EXPECT_FALSE(isWriterTemporaryName("mine.txt"));
}

TEST(AtomicFile, APlaceThatTakesNoFileIsRefusedBeforeAnyWork) {
    const fs::path folder = calligraphy::testing::freshFolder("atomic-file-places");
    checkWritableFolder(folder / "new" / "deeper", "out");
    EXPECT_FALSE(fs::exists(folder / "new")) << "the check creates nothing";
    checkWritableFile(folder / "a.txt", "out");
    EXPECT_TRUE(fs::is_empty(folder)) << "the probe is removed";
    std::ofstream(folder / "a-file") << "x";
    EXPECT_TRUE(
        contains(errorMessage<InputError>([&] { checkWritableFolder(folder / "a-file", "out"); }),
                 "exists and is not a folder"));
    EXPECT_TRUE(contains(
        errorMessage<InputError>([&] { checkWritableFile(folder / "a-file" / "b.txt", "out"); }),
        "a-file is not a folder"));
    EXPECT_TRUE(contains(errorMessage<InputError>([&] { checkWritableFile(folder, "out"); }),
                         "is a folder"));
    EXPECT_TRUE(
        contains(errorMessage<InputError>([] { checkWritableFolder("/proc/x/y", "--cache"); }),
                 "--cache /proc/x/y: cannot write in /proc"));
    EXPECT_TRUE(
        contains(errorMessage<InputError>([] { writeFileAtomically("", std::string_view("x")); }),
                 "empty file name"));
    checkWritableFile("/dev/null", "out");  // written straight through
    EXPECT_EQ(writeErrorReason(ENOSPC), "the disk is full (No space left on device)");
}
