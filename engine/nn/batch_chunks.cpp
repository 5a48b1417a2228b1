// SPDX-License-Identifier: Apache-2.0
#include "nn/batch_chunks.h"

#include <algorithm>

#include "core/parallel.h"

namespace calligraphy::nn {

namespace {
constexpr std::size_t kChunkFloats = std::size_t{128} << 10;  // 512 KB of float32
}  // namespace

int imagesPerChunk(std::size_t floatsPerImage) {
    return static_cast<int>(
        std::max<std::size_t>(1, kChunkFloats / std::max<std::size_t>(1, floatsPerImage)));
}

void forEachChunk(int batch, int chunk, const std::function<void(int first, int count)>& body) {
    const int chunks = (batch + chunk - 1) / chunk;
    if (chunks <= 1) {
        body(0, batch);
        return;
    }
    parallelFor(
        static_cast<std::size_t>(chunks),
        [&](std::size_t c) {
            const int first = static_cast<int>(c) * chunk;
            body(first, std::min(chunk, batch - first));
        },
        kChunkFloats);
}

}  // namespace calligraphy::nn
