// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <atomic>
#include <stdexcept>

namespace calligraphy::batch {

/// Set by SIGINT or SIGTERM while a StopOnSignals lives; the job reads it at its epoch and
/// generation boundaries.
std::atomic<bool>& stopRequestedBySignal();

/// Installs the handlers for a job's duration and restores the previous ones after. The first
/// signal asks the job to stop at its next boundary; a second ends the process at once, for
/// when that boundary is too far away.
class StopOnSignals {
  public:
    StopOnSignals();
    ~StopOnSignals();
    StopOnSignals(const StopOnSignals&) = delete;
    StopOnSignals& operator=(const StopOnSignals&) = delete;

  private:
    void (*previousInt_)(int);
    void (*previousTerm_)(int);
};

/// Thrown from a writer's progress callback when SIGINT or SIGTERM asked to stop (a video
/// between two frames): the writer removes what it half-wrote on the way out, and the batch
/// command line exits with status 130 (128 + SIGINT, as shells report Ctrl-C).
class StoppedBySignal : public std::runtime_error {
  public:
    StoppedBySignal() : std::runtime_error("stopped by SIGINT or SIGTERM; nothing was written") {}
};

inline constexpr int kExitStoppedBySignal = 130;

/// Throws StoppedBySignal when a signal asked to stop.
inline void throwIfStopRequested() {
    if (stopRequestedBySignal().load()) {
        throw StoppedBySignal();
    }
}

}  // namespace calligraphy::batch
