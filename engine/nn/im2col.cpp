// SPDX-License-Identifier: Apache-2.0
#include "nn/im2col.h"

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstring>
#include <map>
#include <vector>

#include "core/parallel.h"
#include "nn/im2col_avx512.h"

namespace calligraphy::nn {

namespace {

// Where each output position of each kernel offset meets the input map: for kernel offset
// k = ky·K + kx and output position j = oy·outW + ox, table[k·spatial + j] is the index of
// in[oy·s − p + ky][ox·s − p + kx] in its map, or mapSize where that falls in the padding.
// One indirection per element replaces the clipping of ever shorter rows (the deep layers'
// maps are 7×7 and 4×4, so the rows' bookkeeping used to cost as much as the copying), and the
// table is the same for every image and channel.
std::vector<int> offsetTable(const ConvGeometry& g) {
    const int spatial = g.outHeight * g.outWidth;
    const int mapSize = g.height * g.width;
    std::vector<int> table(static_cast<std::size_t>(g.kernel) * g.kernel * spatial);
    for (int ky = 0; ky < g.kernel; ++ky) {
        for (int kx = 0; kx < g.kernel; ++kx) {
            int* row = table.data() + static_cast<std::size_t>(ky * g.kernel + kx) * spatial;
            for (int oy = 0; oy < g.outHeight; ++oy) {
                for (int ox = 0; ox < g.outWidth; ++ox) {
                    const int y = oy * g.stride - g.pad + ky, x = ox * g.stride - g.pad + kx;
                    const bool inside = y >= 0 && y < g.height && x >= 0 && x < g.width;
                    row[oy * g.outWidth + ox] = inside ? y * g.width + x : mapSize;
                }
            }
        }
    }
    return table;
}

// The tables depend only on the geometry (and, for folding, the batch's column count), yet
// building one costs as much as using it for a single image: each thread keeps the few it has
// used (a network has half a dozen geometries), so the pool's threads never share one.
template <typename Table, typename Build>
const Table& cachedTable(const ConvGeometry& g, std::size_t columns, Build build) {
    using Key = std::array<std::size_t, 9>;
    static thread_local std::map<Key, Table> cache;
    const Key key{static_cast<std::size_t>(g.channels),
                  static_cast<std::size_t>(g.height),
                  static_cast<std::size_t>(g.width),
                  static_cast<std::size_t>(g.kernel),
                  static_cast<std::size_t>(g.stride),
                  static_cast<std::size_t>(g.pad),
                  static_cast<std::size_t>(g.outHeight),
                  static_cast<std::size_t>(g.outWidth),
                  columns};
    if (const auto found = cache.find(key); found != cache.end()) {
        return found->second;
    }
    if (cache.size() >= 32) {
        cache.clear();  // many batch sizes: start again rather than grow without bound
    }
    return cache.emplace(key, build()).first->second;
}

const std::vector<int>& cachedOffsetTable(const ConvGeometry& g) {
    return cachedTable<std::vector<int>>(g, 0, [&] { return offsetTable(g); });
}

}  // namespace

void im2col(const float* input, int batch, const ConvGeometry& g, float* cols) {
    const std::size_t spatial = static_cast<std::size_t>(g.outHeight) * g.outWidth;
    const std::size_t columns = static_cast<std::size_t>(batch) * spatial;
    const std::size_t mapSize = static_cast<std::size_t>(g.height) * g.width;
    const std::size_t offsets = static_cast<std::size_t>(g.kernel) * g.kernel;
    // The vector path needs no table (it shuffles whole rows); the portable one gathers.
    const std::vector<int>* table = avx512::fits(g) ? nullptr : &cachedOffsetTable(g);
    // Images are independent (each fills its own columns): the result is thread-count free.
    parallelFor(
        static_cast<std::size_t>(batch),
        [&](std::size_t n) {
            if (!table) {
                avx512::unfoldImage(input + n * g.channels * mapSize, g, cols + n * spatial,
                                    columns);
                return;
            }
            static thread_local std::vector<float> map;  // the map and one padding zero
            map.assign(mapSize + 1, 0.0f);
            for (int c = 0; c < g.channels; ++c) {
                std::memcpy(map.data(), input + (n * g.channels + c) * mapSize,
                            sizeof(float) * mapSize);
                for (std::size_t k = 0; k < offsets; ++k) {
                    const int* from = table->data() + k * spatial;
                    float* out = cols + (c * offsets + k) * columns + n * spatial;
                    for (std::size_t j = 0; j < spatial; ++j) {
                        out[j] = map[static_cast<std::size_t>(from[j])];
                    }
                }
            }
        },
        static_cast<std::size_t>(g.channels) * offsets * spatial);
}

namespace {

// col2im as a gather: for each map position, the column entries that fold onto it, as offsets
// k·columns + j from the (image, channel)'s first entry, in ascending kernel offset k — the
// order a scatter over k would add them in, so the sums are the same to the bit. Gathering
// keeps each map value in a register instead of re-reading and re-writing it per offset.
struct FoldTable {
    std::vector<std::size_t> offsets;  // per map position, `first[p]` to `first[p + 1]`
    std::vector<std::size_t> first;
};

FoldTable foldTable(const ConvGeometry& g, std::size_t columns) {
    const std::vector<int>& table = cachedOffsetTable(g);
    const std::size_t spatial = static_cast<std::size_t>(g.outHeight) * g.outWidth;
    const std::size_t mapSize = static_cast<std::size_t>(g.height) * g.width;
    const std::size_t offsets = table.size() / spatial;
    // Two passes, count then place, in one array: a list per map position would cost an
    // allocation each, which for a single image is most of the layer's time.
    FoldTable fold;
    fold.first.assign(mapSize + 1, 0);
    for (const int p : table) {
        if (static_cast<std::size_t>(p) < mapSize) {
            ++fold.first[static_cast<std::size_t>(p) + 1];
        }
    }
    for (std::size_t p = 0; p < mapSize; ++p) {
        fold.first[p + 1] += fold.first[p];
    }
    fold.offsets.resize(fold.first[mapSize]);
    std::vector<std::size_t> next(fold.first.begin(), fold.first.end() - 1);
    for (std::size_t k = 0; k < offsets; ++k) {  // ascending k: the order of the sums
        for (std::size_t j = 0; j < spatial; ++j) {
            const std::size_t p = static_cast<std::size_t>(table[k * spatial + j]);
            if (p < mapSize) {
                fold.offsets[next[p]++] = k * columns + j;
            }
        }
    }
    return fold;
}

}  // namespace

namespace {

// col2im's folding, with each map first set to its channel's bias where channelBias is given,
// and ended with `activation`.
void foldMaps(const float* cols, int batch, const ConvGeometry& g, const float* channelBias,
              Activation activation, float* output) {
    const std::size_t spatial = static_cast<std::size_t>(g.outHeight) * g.outWidth;
    const std::size_t columns = static_cast<std::size_t>(batch) * spatial;
    const std::size_t mapSize = static_cast<std::size_t>(g.height) * g.width;
    const std::size_t offsets = static_cast<std::size_t>(g.kernel) * g.kernel;
    // As in im2col: the vector path folds whole rows and needs no table.
    const FoldTable* fold = avx512::fits(g) ? nullptr : &cachedTable<FoldTable>(g, columns, [&] {
        return foldTable(g, columns);
    });
    // Parallel over (image, channel) maps: each map is written by one job only, and each value
    // sums its entries in a fixed order whatever the thread count.
    parallelFor(
        static_cast<std::size_t>(batch) * g.channels,
        [&](std::size_t job) {
            const std::size_t n = job / g.channels, c = job % g.channels;
            const float* base = cols + c * offsets * columns + n * spatial;
            float* map = output + job * mapSize;
            if (channelBias != nullptr) {
                std::fill_n(map, mapSize, channelBias[c]);
            }
            if (!fold) {
                avx512::foldMap(base, g, columns, map);
            } else {
                for (std::size_t p = 0; p < mapSize; ++p) {
                    float sum = map[p];
                    for (std::size_t e = fold->first[p]; e < fold->first[p + 1]; ++e) {
                        sum += base[fold->offsets[e]];
                    }
                    map[p] = sum;
                }
            }
            activate(activation, map, map, mapSize);
        },
        offsets * spatial);
}

}  // namespace

void col2im(const float* cols, int batch, const ConvGeometry& g, float* output) {
    foldMaps(cols, batch, g, nullptr, Activation::None, output);
}

void col2imBiased(const float* cols, int batch, const ConvGeometry& g, const float* channelBias,
                  Activation activation, float* output) {
    foldMaps(cols, batch, g, channelBias, activation, output);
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
