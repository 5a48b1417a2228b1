#pragma once

#include <cstddef>
#include <functional>

namespace calligraphy::nn {

/// How many images a convolution unfolds at once, given the floats one image unfolds to:
/// enough for efficient matrix products, few enough that the unfolded columns (about 2 MB)
/// stay in cache between the unfolding, the product and the folding back. A function of the
/// layer's shape only, never of the thread count.
int imagesPerChunk(std::size_t floatsPerImage);

/// Calls body(first, count) for consecutive chunks of `chunk` images covering [0, batch).
/// Several chunks run in parallel, one per thread (the products inside then run on that
/// thread alone); a single chunk runs on the calling thread with parallel products.
void forEachChunk(int batch, int chunk, const std::function<void(int first, int count)>& body);

}  // namespace calligraphy::nn
