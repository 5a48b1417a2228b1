// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <atomic>
#include <deque>
#include <filesystem>
#include <mutex>
#include <optional>
#include <thread>

#include "pipeline/main_job_tasks.h"

namespace calligraphy::mpi {

/// Rank 0's own share of the work: one task at a time on a thread of rank 0, told back as the
/// other ranks' messages are (so the scheduler treats rank 0 as one more rank). It never calls
/// MPI: only rank 0's main thread does.
class LocalWorker {
  public:
    struct Event {
        enum Kind { Generation, Checkpoint, Done } kind = Done;
        DeLogLine line;
        FileBundle files;
        MainJobTaskResult result;
    };

    explicit LocalWorker(std::filesystem::path scratch) : scratch_(std::move(scratch)) {}
    ~LocalWorker();
    LocalWorker(const LocalWorker&) = delete;
    LocalWorker& operator=(const LocalWorker&) = delete;

    /// Starts `task` (the previous one must have sent Done).
    void start(const RunConfig& config, const MainJobTask& task, FileBundle inputs);
    /// Asks the running task to stop at its next boundary.
    void stop() { stop_.store(true); }
    /// The next event, if any.
    std::optional<Event> poll();

  private:
    void push(Event event);

    std::filesystem::path scratch_;
    std::atomic<bool> stop_{false};
    std::thread thread_;
    std::mutex mutex_;
    std::deque<Event> events_;
};

}  // namespace calligraphy::mpi
