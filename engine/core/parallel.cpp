#include "core/parallel.h"

#include <algorithm>
#include <atomic>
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

// Starting a thread costs tens of microseconds, which a batch-1 network pass (a dozen
// parallel loops of ~50 µs each) cannot afford: the workers are started once and wait for
// jobs. One job runs at a time; a parallelFor called from inside a job runs serially.
class ThreadPool {
  public:
    static ThreadPool& instance() {
        static ThreadPool pool;
        return pool;
    }

    void run(std::size_t count, const std::function<void(std::size_t)>& body, std::size_t threads) {
        std::unique_lock<std::mutex> jobLock(jobMutex_);  // one job at a time
        {
            std::lock_guard<std::mutex> lock(mutex_);
            body_ = &body;
            count_ = count;
            next_ = 0;
            failed_ = false;
            error_ = nullptr;
            helpers_ = std::min(threads - 1, workers_.size());
            active_ = helpers_;
            ++generation_;
            published_.store(generation_, std::memory_order_release);
        }
        wake_.notify_all();
        work();
        std::unique_lock<std::mutex> lock(mutex_);
        done_.wait(lock, [&] { return active_ == 0; });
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
            // Spin a little before sleeping: a network pass posts a dozen jobs in quick
            // succession, and waking a sleeping thread costs more than most of them.
            for (int spin = 0; spin < 20000 && published_.load(std::memory_order_acquire) == seen;
                 ++spin) {
                std::this_thread::yield();
            }
            {
                std::unique_lock<std::mutex> lock(mutex_);
                wake_.wait(lock, [&] { return generation_ != seen; });
                seen = generation_;
                if (stopping_) {
                    return;
                }
                if (index > helpers_) {
                    continue;  // this job wants fewer threads
                }
            }
            work();
            std::lock_guard<std::mutex> lock(mutex_);
            if (--active_ == 0) {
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
    std::size_t helpers_ = 0, active_ = 0;
    std::uint64_t generation_ = 0;
    std::atomic<std::uint64_t> published_{0};  // generation_, readable without the lock
    bool stopping_ = false;
    static thread_local bool inJob_;
};

thread_local bool ThreadPool::inJob_ = false;

// Starting and joining work costs a few microseconds; below this much work it loses.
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
