// SPDX-License-Identifier: Apache-2.0
// The engine's thread pool (core/parallel.h): every parallel loop of the network, the writer and
// the learner goes through it, so it must hand out each index exactly once, never lose a job
// between its spinning and sleeping waits, and survive exceptions and nested or concurrent use.

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <numeric>
#include <stdexcept>
#include <thread>
#include <vector>

#include "core/parallel.h"

using namespace calligraphy;

namespace {
constexpr std::size_t kLargeWork = std::size_t{1} << 20;  // always worth sharing

// Runs a loop of `count` indices and returns how often each index ran.
std::vector<int> visits(std::size_t count) {
    std::vector<std::atomic<int>> counts(count);
    parallelFor(
        count, [&](std::size_t i) { counts[i].fetch_add(1, std::memory_order_relaxed); },
        kLargeWork);
    std::vector<int> result;
    for (const std::atomic<int>& c : counts) {
        result.push_back(c.load());
    }
    return result;
}
}  // namespace

TEST(Parallel, RunsEveryIndexExactlyOnce) {
    for (const std::size_t count : {1u, 2u, 3u, 17u, 10000u}) {
        EXPECT_EQ(visits(count), std::vector<int>(count, 1)) << count << " indices";
    }
    EXPECT_TRUE(visits(0).empty());
}

// A network pass posts a dozen jobs back to back while the helpers spin: a hand-off lost in
// that race would hang here (CTest's timeout) or drop indices.
TEST(Parallel, ManyShortJobsInARowAllComplete) {
    std::vector<long> sums(4, 0);
    for (int job = 0; job < 50000; ++job) {
        parallelFor(
            sums.size(), [&](std::size_t i) { sums[i] += static_cast<long>(i) + 1; }, kLargeWork);
    }
    EXPECT_EQ(sums, (std::vector<long>{50000, 100000, 150000, 200000}));
}

// Between jobs further apart than their spin, the helpers go to sleep and must be woken.
TEST(Parallel, JobsAfterTheHelpersFellAsleepComplete) {
    for (int job = 0; job < 10; ++job) {
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
        EXPECT_EQ(visits(64), std::vector<int>(64, 1)) << "job " << job;
    }
}

TEST(Parallel, RethrowsTheFirstExceptionAndStaysUsable) {
    EXPECT_THROW(parallelFor(
                     100,
                     [](std::size_t i) {
                         if (i == 37) {
                             throw std::runtime_error("index 37");
                         }
                     },
                     kLargeWork),
                 std::runtime_error);
    EXPECT_EQ(visits(100), std::vector<int>(100, 1));
}

TEST(Parallel, NestedLoopsRunEveryInnerIndex) {
    std::vector<std::atomic<int>> counts(8 * 8);
    parallelFor(
        8,
        [&](std::size_t outer) {
            parallelFor(
                8, [&](std::size_t inner) { counts[outer * 8 + inner].fetch_add(1); }, kLargeWork);
        },
        kLargeWork);
    for (const std::atomic<int>& c : counts) {
        EXPECT_EQ(c.load(), 1);
    }
}

// The studio's worker thread and the GUI thread can both start loops: they take turns.
TEST(Parallel, ConcurrentCallersEachGetTheirOwnLoop) {
    std::atomic<int> wrong{0};
    const auto caller = [&] {
        for (int job = 0; job < 2000; ++job) {
            if (visits(16) != std::vector<int>(16, 1)) {
                ++wrong;
            }
        }
    };
    std::thread first(caller), second(caller);
    first.join();
    second.join();
    EXPECT_EQ(wrong.load(), 0);
}

TEST(Parallel, SmallJobsAndOneThreadRunOnTheCaller) {
    const std::thread::id caller = std::this_thread::get_id();
    std::atomic<int> elsewhere{0};
    parallelFor(
        100, [&](std::size_t) { elsewhere += std::this_thread::get_id() != caller; }, 1);
    EXPECT_EQ(elsewhere.load(), 0) << "100 units of work are not worth sharing";

    ::setenv("CALLIGRAPHY_THREADS", "1", 1);
    EXPECT_EQ(workerThreadCount(), 1u);
    parallelFor(
        1000, [&](std::size_t) { elsewhere += std::this_thread::get_id() != caller; }, kLargeWork);
    ::unsetenv("CALLIGRAPHY_THREADS");
    EXPECT_EQ(elsewhere.load(), 0) << "CALLIGRAPHY_THREADS=1 keeps every index on the caller";
}
