// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstddef>
#include <functional>

namespace calligraphy::nn {

/// How many images a convolution unfolds at once, given the floats one image unfolds to:
/// enough for efficient matrix products, few enough that the unfolded columns (about 512 KB)
/// stay in the core's own cache between the unfolding, the product and the folding back (2 MB
/// chunks left the folding waiting on the shared cache: scoring 5–10 % slower), and enough
/// chunks for both cores at the batch of 60. A function of the layer's shape only, never of
/// the thread count.
int imagesPerChunk(std::size_t floatsPerImage);

/// Calls body(first, count) for consecutive chunks of `chunk` images covering [0, batch).
/// Several chunks run in parallel, one per thread (the products inside then run on that
/// thread alone); a single chunk runs on the calling thread with parallel products.
void forEachChunk(int batch, int chunk, const std::function<void(int first, int count)>& body);

}  // namespace calligraphy::nn
