// SPDX-License-Identifier: Apache-2.0
#include "task_worker.h"

#include <csignal>
#include <cstdlib>
#include <iostream>

#include <unistd.h>

#include "core/process_identity.h"
#include "core/process_scratch.h"
#include "mpi_channel.h"
#include "pipeline/main_job_tasks.h"
#include "pipeline/run_config.h"
#include "task_messages.h"

namespace calligraphy::mpi {

namespace fs = std::filesystem;

namespace {

// For the tests of a rank that dies: CALLIGRAPHY_TEST_KILL_RANK=R:N kills rank R with SIGKILL
// after its N-th learning generation, as the kernel's OOM killer or a failed machine would.
int generationsBeforeDeath() {
    const char* setting = std::getenv("CALLIGRAPHY_TEST_KILL_RANK");
    if (setting == nullptr) {
        return 0;
    }
    const std::string text(setting);
    const std::size_t colon = text.find(':');
    if (colon == std::string::npos || std::atoi(text.substr(0, colon).c_str()) != worldRank()) {
        return 0;
    }
    return std::atoi(text.substr(colon + 1).c_str());
}

MainJobTaskResult runOrder(const TaskOrder& order, const fs::path& scratch,
                           std::atomic<bool>& stop) {
    const RunConfig config =
        parseRunConfig(order.configJson, "the configuration from rank 0", fs::path("/"));
    MainJobTaskHooks hooks;
    hooks.stop = &stop;
    hooks.onGeneration = [&stop](const DeLogLine& line) {
        static const int dieAfter = generationsBeforeDeath();
        static int generations = 0;
        if (++generations == dieAfter) {
            std::raise(SIGKILL);
        }
        send(0, kTagProgress, encodeGeneration(line));
        if (poll(0, kTagStop)) {
            stop.store(true);
        }
    };
    hooks.onCheckpoint = [](const FileBundle& files) {
        send(0, kTagCheckpoint, encodeBundle(files));
    };
    return runMainJobTask(config, order.task, scratch, order.inputs, hooks);
}

}  // namespace

fs::path prepareScratchFolder() {
    constexpr const char* kPrefix = "calligraphy-mpi";
    const char* tmp = std::getenv("TMPDIR");
    const fs::path base = tmp != nullptr && *tmp != '\0' ? fs::path(tmp) : fs::path("/tmp");
    removeDeadProcessScratch(base, kPrefix);
    return processScratchFolder(base, kPrefix);
}

int runWorkerRank(std::atomic<bool>& stop) {
    send(0, kTagHello, std::to_string(getpid()) + " " + thisHostName());
    const fs::path scratch = prepareScratchFolder();
    for (;;) {
        const Message message = receive(0);
        if (message.tag == kTagQuit) {
            break;
        }
        if (message.tag != kTagTask) {
            continue;  // a stop that came after its task ended
        }
        MainJobTaskResult result;
        try {
            result = runOrder(decodeTaskOrder(message.bytes), scratch / "task", stop);
        } catch (const std::exception& error) {
            result.failure =
                std::string("rank ") + std::to_string(worldRank()) + ": " + error.what();
        }
        send(0, kTagDone, encodeTaskResult(result));
        std::error_code ignored;
        fs::remove_all(scratch, ignored);
    }
    return 0;
}

}  // namespace calligraphy::mpi
