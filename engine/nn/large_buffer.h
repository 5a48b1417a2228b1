// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstddef>
#include <cstdlib>
#include <new>
#include <vector>

namespace calligraphy::nn {

/// Allocates big arrays (activations, im2col scratch: tens of megabytes at batch 480) on
/// 2 MiB boundaries and asks the kernel for transparent huge pages. Why: the first pass over a
/// fresh buffer faults in every 4 KiB page, and on the virtual machines we run on one fault
/// costs about 12 µs — a first batch of 480 images spent 0.8 s of its 0.9 s faulting. Small
/// arrays use the ordinary allocator.
void* allocateLarge(std::size_t bytes);
void freeLarge(void* pointer, std::size_t bytes) noexcept;

template <typename T>
struct LargeBufferAllocator {
    using value_type = T;
    LargeBufferAllocator() = default;
    template <typename U>
    LargeBufferAllocator(const LargeBufferAllocator<U>&) noexcept {}
    T* allocate(std::size_t n) { return static_cast<T*>(allocateLarge(n * sizeof(T))); }
    void deallocate(T* pointer, std::size_t n) noexcept { freeLarge(pointer, n * sizeof(T)); }
    template <typename U>
    bool operator==(const LargeBufferAllocator<U>&) const noexcept {
        return true;
    }
    template <typename U>
    bool operator!=(const LargeBufferAllocator<U>&) const noexcept {
        return false;
    }
};

/// The float storage of tensors and layer scratch.
using FloatBuffer = std::vector<float, LargeBufferAllocator<float>>;

}  // namespace calligraphy::nn
