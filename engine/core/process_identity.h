// SPDX-License-Identifier: Apache-2.0
#pragma once

// Which machine this is and whether a process of it still runs: what the run folder's lock and
// the scratch folders of killed processes are judged by.

#include <string>

namespace calligraphy {

/// This machine's host name ("unknown-host" when the system will not say).
std::string thisHostName();

/// True unless process `pid` of this machine certainly does not exist (a process of another user
/// answers EPERM: it exists). False for pid ≤ 0.
bool processRunning(long pid);

}  // namespace calligraphy
