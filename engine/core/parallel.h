// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstddef>
#include <functional>

namespace calligraphy {

/// The number of worker threads the engine uses: CALLIGRAPHY_THREADS if set (≥ 1), otherwise
/// the hardware concurrency.
unsigned workerThreadCount();

/// Calls body(i) for every i in [0, count) on up to workerThreadCount() threads, each index
/// exactly once. Indices are handed out dynamically, so body must not depend on which thread
/// runs it; results written to index-owned slots are then identical for any thread count.
/// The first exception thrown by a body is rethrown after all threads stop.
/// `workPerItem` is a rough cost of one body call (e.g. elements touched): when the whole job
/// is too small to pay for sharing (under ~100k), it runs on the calling thread.
void parallelFor(std::size_t count, const std::function<void(std::size_t)>& body,
                 std::size_t workPerItem = 1u << 20);

}  // namespace calligraphy
