// SPDX-License-Identifier: Apache-2.0
#include "batch/stop_on_signals.h"

#include <csignal>

namespace calligraphy::batch {

namespace {

// A lock-free atomic is async-signal-safe.
std::atomic<bool> stopRequested{false};
static_assert(std::atomic<bool>::is_always_lock_free);

extern "C" void requestStop(int signal) {
    stopRequested.store(true);
    std::signal(signal, SIG_DFL);
}

}  // namespace

std::atomic<bool>& stopRequestedBySignal() {
    return stopRequested;
}

StopOnSignals::StopOnSignals() {
    stopRequested.store(false);
    previousInt_ = std::signal(SIGINT, requestStop);
    previousTerm_ = std::signal(SIGTERM, requestStop);
}

StopOnSignals::~StopOnSignals() {
    std::signal(SIGINT, previousInt_);
    std::signal(SIGTERM, previousTerm_);
}

}  // namespace calligraphy::batch
