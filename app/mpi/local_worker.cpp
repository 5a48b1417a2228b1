// SPDX-License-Identifier: Apache-2.0
#include "local_worker.h"

namespace calligraphy::mpi {

LocalWorker::~LocalWorker() {
    stop_.store(true);
    if (thread_.joinable()) {
        thread_.join();
    }
    std::error_code ignored;
    std::filesystem::remove_all(scratch_, ignored);
}

void LocalWorker::start(const RunConfig& config, const MainJobTask& task, FileBundle inputs) {
    if (thread_.joinable()) {
        thread_.join();  // it has sent Done: it is finishing or finished
    }
    thread_ = std::thread([this, config, task, inputs = std::move(inputs)] {
        MainJobTaskHooks hooks;
        hooks.stop = &stop_;
        hooks.onGeneration = [this](const DeLogLine& line) {
            push({Event::Generation, line, {}, {}});
        };
        hooks.onCheckpoint = [this](const FileBundle& files) {
            push({Event::Checkpoint, {}, files, {}});
        };
        MainJobTaskResult result =
            runMainJobTask(config, task, scratch_ / "task", inputs, hooks);  // never throws
        push({Event::Done, {}, {}, std::move(result)});
    });
}

std::optional<LocalWorker::Event> LocalWorker::poll() {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (events_.empty()) {
        return std::nullopt;
    }
    Event event = std::move(events_.front());
    events_.pop_front();
    return event;
}

void LocalWorker::push(Event event) {
    const std::lock_guard<std::mutex> lock(mutex_);
    events_.push_back(std::move(event));
}

}  // namespace calligraphy::mpi
