#include "core/parallel.h"

#include <algorithm>
#include <atomic>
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
    return std::max(1u, std::thread::hardware_concurrency());
}

namespace {
// Starting and joining a thread costs tens of microseconds; below this much work it loses.
constexpr std::size_t kMinimumParallelWork = 100000;
}  // namespace

void parallelFor(std::size_t count, const std::function<void(std::size_t)>& body,
                 std::size_t workPerItem) {
    const std::size_t threads = std::min<std::size_t>(workerThreadCount(), count);
    if (threads <= 1 || count * workPerItem < kMinimumParallelWork) {
        for (std::size_t i = 0; i < count; ++i) {
            body(i);
        }
        return;
    }
    std::atomic<std::size_t> next{0};
    std::atomic<bool> failed{false};
    std::exception_ptr firstError;
    std::mutex errorMutex;
    auto worker = [&] {
        for (std::size_t i = next++; i < count && !failed; i = next++) {
            try {
                body(i);
            } catch (...) {
                std::lock_guard<std::mutex> lock(errorMutex);
                if (!firstError) {
                    firstError = std::current_exception();
                }
                failed = true;
            }
        }
    };
    std::vector<std::thread> pool;
    for (std::size_t t = 1; t < threads; ++t) {
        pool.emplace_back(worker);
    }
    worker();
    for (std::thread& thread : pool) {
        thread.join();
    }
    if (firstError) {
        std::rethrow_exception(firstError);
    }
}

}  // namespace calligraphy
