#include "nn/im2col.h"

#include <algorithm>
#include <cstddef>
#include <cstring>

#include "core/parallel.h"

namespace calligraphy::nn {

namespace {

std::size_t index(std::size_t a, std::size_t stride, std::size_t b) {
    return a * stride + b;
}

// The output columns ox whose input column x = ox·stride − pad + k lies inside [0, width):
// [first, last). Computing the range once keeps the bounds test out of the inner loops,
// which then run branch-free (and vectorise) over thousands of columns.
struct ValidRange {
    int first, last;
};

ValidRange validRange(int out, int stride, int pad, int k, int size) {
    const int offset = k - pad;  // x = ox·stride + offset
    int first = offset >= 0 ? 0 : (-offset + stride - 1) / stride;
    int last = (size - 1 - offset) >= 0 ? (size - 1 - offset) / stride + 1 : 0;
    first = std::min(first, out);
    last = std::clamp(last, first, out);
    return {first, last};
}

}  // namespace

void im2col(const float* input, int batch, const ConvGeometry& g, float* cols) {
    const std::size_t spatial = static_cast<std::size_t>(g.outHeight) * g.outWidth;
    const std::size_t columns = static_cast<std::size_t>(batch) * spatial;
    const std::size_t mapSize = static_cast<std::size_t>(g.height) * g.width;
    const int rows = g.channels * g.kernel * g.kernel;
    // Rows are independent: each thread fills whole rows, so the result is thread-count free.
    parallelFor(
        static_cast<std::size_t>(rows),
        [&](std::size_t row) {
            const int c = static_cast<int>(row) / (g.kernel * g.kernel);
            const int ky = (static_cast<int>(row) / g.kernel) % g.kernel;
            const int kx = static_cast<int>(row) % g.kernel;
            const ValidRange xs = validRange(g.outWidth, g.stride, g.pad, kx, g.width);
            float* out = cols + row * columns;
            for (int n = 0; n < batch; ++n) {
                const float* map = input + (static_cast<std::size_t>(n) * g.channels + c) * mapSize;
                for (int oy = 0; oy < g.outHeight; ++oy) {
                    const int y = oy * g.stride - g.pad + ky;
                    float* dst = out + index(static_cast<std::size_t>(n), spatial,
                                             static_cast<std::size_t>(oy) * g.outWidth);
                    if (y < 0 || y >= g.height) {
                        std::memset(dst, 0, sizeof(float) * static_cast<std::size_t>(g.outWidth));
                        continue;
                    }
                    const float* src = map + static_cast<std::size_t>(y) * g.width;
                    const int offset = kx - g.pad;
                    for (int ox = 0; ox < xs.first; ++ox) {
                        dst[ox] = 0.0f;
                    }
                    for (int ox = xs.first; ox < xs.last; ++ox) {
                        dst[ox] = src[ox * g.stride + offset];
                    }
                    for (int ox = xs.last; ox < g.outWidth; ++ox) {
                        dst[ox] = 0.0f;
                    }
                }
            }
        },
        columns);
}

void col2im(const float* cols, int batch, const ConvGeometry& g, float* output) {
    const std::size_t spatial = static_cast<std::size_t>(g.outHeight) * g.outWidth;
    const std::size_t columns = static_cast<std::size_t>(batch) * spatial;
    const std::size_t mapSize = static_cast<std::size_t>(g.height) * g.width;
    // Parallel over (image, channel) maps: each map receives only its own rows' entries, so
    // no two threads write one value and the summation order is fixed.
    parallelFor(
        static_cast<std::size_t>(batch) * g.channels,
        [&](std::size_t job) {
            const int n = static_cast<int>(job) / g.channels;
            const int c = static_cast<int>(job) % g.channels;
            float* map = output + (static_cast<std::size_t>(n) * g.channels + c) * mapSize;
            for (int ky = 0; ky < g.kernel; ++ky) {
                for (int kx = 0; kx < g.kernel; ++kx) {
                    const ValidRange xs = validRange(g.outWidth, g.stride, g.pad, kx, g.width);
                    const std::size_t row =
                        (static_cast<std::size_t>(c) * g.kernel + ky) * g.kernel + kx;
                    const float* src = cols + row * columns + static_cast<std::size_t>(n) * spatial;
                    for (int oy = 0; oy < g.outHeight; ++oy) {
                        const int y = oy * g.stride - g.pad + ky;
                        if (y < 0 || y >= g.height) {
                            continue;
                        }
                        float* dst = map + static_cast<std::size_t>(y) * g.width;
                        const int offset = kx - g.pad;
                        const float* line = src + static_cast<std::size_t>(oy) * g.outWidth;
                        for (int ox = xs.first; ox < xs.last; ++ox) {
                            dst[ox * g.stride + offset] += line[ox];
                        }
                    }
                }
            }
        },
        static_cast<std::size_t>(g.kernel) * g.kernel * spatial);
}

void batchToChannelMajor(const float* nchw, int batch, int channels, int spatial, float* cm) {
    const std::size_t s = static_cast<std::size_t>(spatial);
    for (int n = 0; n < batch; ++n) {
        for (int c = 0; c < channels; ++c) {
            std::memcpy(cm + (static_cast<std::size_t>(c) * batch + n) * s,
                        nchw + (static_cast<std::size_t>(n) * channels + c) * s, sizeof(float) * s);
        }
    }
}

void channelMajorToBatch(const float* cm, int batch, int channels, int spatial, float* nchw) {
    const std::size_t s = static_cast<std::size_t>(spatial);
    for (int n = 0; n < batch; ++n) {
        for (int c = 0; c < channels; ++c) {
            std::memcpy(nchw + (static_cast<std::size_t>(n) * channels + c) * s,
                        cm + (static_cast<std::size_t>(c) * batch + n) * s, sizeof(float) * s);
        }
    }
}

}  // namespace calligraphy::nn
