// SPDX-License-Identifier: Apache-2.0
// The scratch folders of processes (core/process_scratch.h): a killed process's folder goes; a
// live one's, another host's or one named otherwise stays. (Another user's stays too, by its
// owner: not tested here, where the tests may run as root with no second user.)

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/process_identity.h"
#include "core/process_scratch.h"
#include "support/dead_process.h"
#include "support/test_files.h"

using namespace calligraphy;
using calligraphy::testing::deadProcessId;
namespace fs = std::filesystem;

TEST(ProcessScratch, OnlyTheFoldersOfDeadProcessesOfThisHostGo) {
    const fs::path base = calligraphy::testing::freshFolder("process-scratch");
    const std::string host = thisHostName();
    const fs::path mine = processScratchFolder(base, "job");
    EXPECT_EQ(mine.filename().string(), "job-" + host + "-pid" + std::to_string(::getpid()));
    const fs::path dead = base / ("job-" + host + "-pid" + std::to_string(deadProcessId()));
    const fs::path parent = base / ("job-" + host + "-pid" + std::to_string(::getppid()));
    const fs::path otherHost = base / ("job-" + host + "x-pid" + std::to_string(deadProcessId()));
    const fs::path otherPrefix = base / ("work-" + host + "-pid" + std::to_string(deadProcessId()));
    const fs::path notAPid = base / ("job-" + host + "-pid12a");
    for (const fs::path& folder : {mine, dead, parent, otherHost, otherPrefix, notAPid}) {
        fs::create_directories(folder / "task");
        std::ofstream(folder / "task" / "checkpoint") << "what a killed rank left";
    }
    EXPECT_EQ(removeDeadProcessScratch(base, "job"), 1);
    EXPECT_FALSE(fs::exists(dead));
    for (const fs::path& folder : {mine, parent, otherHost, otherPrefix, notAPid}) {
        EXPECT_TRUE(fs::exists(folder / "task" / "checkpoint")) << folder;
    }
    EXPECT_EQ(removeDeadProcessScratch(base, "job"), 0);
    EXPECT_EQ(removeDeadProcessScratch(base / "missing", "job"), 0);  // no folder: nothing to do
}

TEST(ProcessIdentity, TellsALiveProcessFromADeadOne) {
    EXPECT_TRUE(processRunning(::getpid()));
    EXPECT_TRUE(processRunning(1));  // init: another user's where not root, still running
    EXPECT_FALSE(processRunning(deadProcessId()));
    EXPECT_FALSE(processRunning(0));
    EXPECT_FALSE(thisHostName().empty());
}
