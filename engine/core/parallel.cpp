// SPDX-License-Identifier: Apache-2.0
#include "core/parallel.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace calligraphy {

unsigned workerThreadCount() {
    if (const char* text = std::getenv("CALLIGRAPHY_THREADS")) {
        const long value = std::strtol(text, nullptr, 10);
        if (value >= 1) {
            return static_cast<unsigned>(value);
        }
    }
    // Asked once: glibc answers hardware_concurrency() by reading /sys/devices/system/cpu/online
    // (open, read, close) every time, about 5 µs on our virtual machines, and every parallel
    // loop asks — hundreds of times per network pass. The environment is read each time (a
    // test changes it), a scan of a few dozen strings.
    static const unsigned hardware = std::max(1u, std::thread::hardware_concurrency());
    return hardware;
}

namespace {

// Waits briefly by spinning, for the hand-offs of a network pass: a batch-1 pass posts a
// dozen jobs of 10–80 µs each, and putting a thread to sleep and waking it costs tens of
// microseconds in our virtual machines — as much as the job. `pause` keeps the spin off the
// memory bus and out of the kernel (std::this_thread::yield is a system call each time).
// Returns whether ready() became true within about `budget`; after that the caller sleeps.
template <typename Ready>
bool spinUntil(Ready ready, std::chrono::microseconds budget) {
    const auto deadline = std::chrono::steady_clock::now() + budget;
    for (;;) {
        for (int i = 0; i < 64; ++i) {
            if (ready()) {
                return true;
            }
#if defined(__x86_64__) || defined(__i386__)
            __builtin_ia32_pause();
#endif
        }
        if (std::chrono::steady_clock::now() > deadline) {
            return ready();
        }
    }
}

// Long enough to bridge the serial steps between a pass's parallel loops (a few to 15 µs),
// short enough not to keep a core from other work for long when none comes.
constexpr std::chrono::microseconds kSpin{50};

// Starting a thread costs tens of microseconds, which a batch-1 network pass cannot afford:
// the workers are started once and wait for jobs. One job runs at a time; a parallelFor
// called from inside a job runs serially.
//
// A helper takes part in a job only if it joins while the job is open, and the caller, once
// every index is handed out, closes the job and waits for the helpers that joined — never for
// one that has not woken yet. So a helper that the operating system has not scheduled (two
// processes' pools on two cores, as under `ctest -j2`) costs the caller nothing: it does the
// indices itself.
class ThreadPool {
  public:
    static ThreadPool& instance() {
        static ThreadPool pool;
        return pool;
    }

    void run(std::size_t count, const std::function<void(std::size_t)>& body, std::size_t threads) {
        std::lock_guard<std::mutex> jobLock(jobMutex_);  // one job at a time
        // No helper is inside the job now (the last run waited for them), so its fields are
        // ours; a helper that tried to join the last job too late may still hold a count in
        // `members_`, so opening subtracts the closed mark instead of storing zero.
        body_ = &body;
        count_ = count;
        next_.store(0, std::memory_order_relaxed);
        failed_.store(false, std::memory_order_relaxed);
        error_ = nullptr;
        helpers_ = std::min(threads - 1, workers_.size());
        members_.fetch_sub(kClosed, std::memory_order_release);  // open
        {
            std::lock_guard<std::mutex> lock(mutex_);
            published_.fetch_add(1, std::memory_order_release);
        }
        wake_.notify_all();
        work();
        // Every index is handed out: let no one else join, then wait for those inside.
        const auto joined = [&] {
            return (members_.load(std::memory_order_acquire) & ~kClosed) == 0;
        };
        members_.fetch_add(kClosed, std::memory_order_acq_rel);
        if (!spinUntil(joined, kSpin)) {
            std::unique_lock<std::mutex> lock(mutex_);
            done_.wait(lock, joined);
        }
        body_ = nullptr;
        if (error_) {
            std::rethrow_exception(error_);
        }
    }

    static bool insideJob() { return inJob_; }

  private:
    // members_ counts the helpers inside the current job, plus kClosed while no job is open.
    static constexpr std::uint64_t kClosed = std::uint64_t{1} << 32;

    ThreadPool() {
        const unsigned threads = std::max(1u, std::thread::hardware_concurrency());
        for (unsigned i = 1; i < std::max(threads, 2u); ++i) {
            workers_.emplace_back([this, i] { loop(i); });
        }
    }

    ~ThreadPool() {
        {
            std::lock_guard<std::mutex> lock(mutex_);
            stopping_ = true;
            published_.fetch_add(1, std::memory_order_release);
        }
        wake_.notify_all();
        for (std::thread& worker : workers_) {
            worker.join();
        }
    }

    void loop(std::size_t index) {
        std::uint64_t seen = 0;
        const auto published = [&] { return published_.load(std::memory_order_acquire) != seen; };
        for (;;) {
            if (!spinUntil(published, kSpin)) {
                std::unique_lock<std::mutex> lock(mutex_);
                wake_.wait(lock, published);
            }
            seen = published_.load(std::memory_order_acquire);
            if (stopping_.load(std::memory_order_acquire)) {
                return;
            }
            // Join: only if the job is still open (else it is done, or a later one is being
            // set up); inside, its fields stay put until we leave.
            if ((members_.fetch_add(1, std::memory_order_acq_rel) & kClosed) == 0 &&
                index <= helpers_) {
                work();
            }
            leave();
        }
    }

    void leave() {
        if (members_.fetch_sub(1, std::memory_order_acq_rel) == kClosed + 1) {
            // The last one out of a closed job: under the lock, so a caller that has just
            // found us inside and is about to sleep cannot miss this.
            std::lock_guard<std::mutex> lock(mutex_);
            done_.notify_all();
        }
    }

    void work() {
        inJob_ = true;
        for (std::size_t i = next_++; i < count_ && !failed_; i = next_++) {
            try {
                (*body_)(i);
            } catch (...) {
                std::lock_guard<std::mutex> lock(mutex_);
                if (!error_) {
                    error_ = std::current_exception();
                }
                failed_ = true;
            }
        }
        inJob_ = false;
    }

    std::vector<std::thread> workers_;
    std::mutex jobMutex_, mutex_;
    std::condition_variable wake_, done_;
    const std::function<void(std::size_t)>* body_ = nullptr;
    std::size_t count_ = 0;
    std::atomic<std::size_t> next_{0};
    std::atomic<bool> failed_{false};
    std::exception_ptr error_;
    std::size_t helpers_ = 0;
    std::atomic<std::uint64_t> members_{kClosed};
    // Counts the jobs (and the stop) announced; changed under mutex_, so that a helper
    // about to sleep on wake_ cannot miss one.
    std::atomic<std::uint64_t> published_{0};
    std::atomic<bool> stopping_{false};
    static thread_local bool inJob_;
};

thread_local bool ThreadPool::inJob_ = false;

// Handing a job to a spinning helper and waiting for it costs about 0.3 µs, to a sleeping one
// tens of microseconds; but below this much work, splitting it also splits its data between
// the two cores' caches, and the next step reads it back across: measured, it loses.
constexpr std::size_t kMinimumParallelWork = 100000;

}  // namespace

void parallelFor(std::size_t count, const std::function<void(std::size_t)>& body,
                 std::size_t workPerItem) {
    const std::size_t threads = std::min<std::size_t>(workerThreadCount(), count);
    if (threads <= 1 || count * workPerItem < kMinimumParallelWork || ThreadPool::insideJob()) {
        for (std::size_t i = 0; i < count; ++i) {
            body(i);
        }
        return;
    }
    ThreadPool::instance().run(count, body, threads);
}

}  // namespace calligraphy
