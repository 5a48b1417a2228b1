// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <atomic>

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

}  // namespace calligraphy::batch
