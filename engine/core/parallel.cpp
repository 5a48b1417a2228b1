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

// The caller's wait for its helpers is short (they started with it); a worker's wait for the
// next job spans the serial parts between a pass's parallel loops, and a little more.
constexpr std::chrono::microseconds kCallerSpin{2000};
constexpr std::chrono::microseconds kWorkerSpin{200};

// Starting a thread costs tens of microseconds, which a batch-1 network pass cannot afford:
// the workers are started once and wait for jobs. One job runs at a time; a parallelFor
// called from inside a job runs serially.
class ThreadPool {
  public:
    static ThreadPool& instance() {
        static ThreadPool pool;
        return pool;
    }

    void run(std::size_t count, const std::function<void(std::size_t)>& body, std::size_t threads) {
        std::lock_guard<std::mutex> jobLock(jobMutex_);  // one job at a time
        {
            std::lock_guard<std::mutex> lock(mutex_);
            body_ = &body;
            count_ = count;
            next_ = 0;
            failed_ = false;
            error_ = nullptr;
            helpers_ = std::min(threads - 1, workers_.size());
            pending_.store(helpers_, std::memory_order_relaxed);
            ++generation_;
            published_.store(generation_, std::memory_order_release);
        }
        wake_.notify_all();
        work();
        const auto helpersDone = [&] { return pending_.load(std::memory_order_acquire) == 0; };
        if (!spinUntil(helpersDone, kCallerSpin)) {
            std::unique_lock<std::mutex> lock(mutex_);
            done_.wait(lock, helpersDone);
        }
        body_ = nullptr;
        if (error_) {
            std::rethrow_exception(error_);
        }
    }

    static bool insideJob() { return inJob_; }

  private:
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
            ++generation_;
            published_.store(generation_, std::memory_order_release);
        }
        wake_.notify_all();
        for (std::thread& worker : workers_) {
            worker.join();
        }
    }

    void loop(std::size_t index) {
        std::uint64_t seen = 0;
        for (;;) {
            spinUntil([&] { return published_.load(std::memory_order_acquire) != seen; },
                      kWorkerSpin);
            bool helps = false;
            {
                std::unique_lock<std::mutex> lock(mutex_);
                wake_.wait(lock, [&] { return generation_ != seen; });
                seen = generation_;
                if (stopping_) {
                    return;
                }
                helps = index <= helpers_;  // else this job wants fewer threads
            }
            if (!helps) {
                continue;
            }
            work();
            if (pending_.fetch_sub(1, std::memory_order_acq_rel) == 1) {
                // Under the lock, so a caller that has just found helpers pending and is about
                // to sleep cannot miss this.
                std::lock_guard<std::mutex> lock(mutex_);
                done_.notify_all();
            }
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
    std::atomic<std::size_t> pending_{0};  // helpers still working on the current job
    std::uint64_t generation_ = 0;
    std::atomic<std::uint64_t> published_{0};  // generation_, readable without the lock
    bool stopping_ = false;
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
