// SPDX-License-Identifier: Apache-2.0
#include "nn/large_buffer.h"

#include <sys/mman.h>

namespace calligraphy::nn {

namespace {
constexpr std::size_t kHugePage = std::size_t{2} << 20;
constexpr std::size_t kLargeThreshold = std::size_t{1} << 20;
}  // namespace

void* allocateLarge(std::size_t bytes) {
    if (bytes < kLargeThreshold) {
        return ::operator new(bytes);
    }
    const std::size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage;
    void* pointer = std::aligned_alloc(kHugePage, rounded);
    if (pointer == nullptr) {
        throw std::bad_alloc();
    }
    // Advice only: where transparent huge pages are off, this fails harmlessly.
    ::madvise(pointer, rounded, MADV_HUGEPAGE);
    return pointer;
}

void freeLarge(void* pointer, std::size_t bytes) noexcept {
    if (bytes < kLargeThreshold) {
        ::operator delete(pointer);
    } else {
        std::free(pointer);
    }
}

}  // namespace calligraphy::nn
