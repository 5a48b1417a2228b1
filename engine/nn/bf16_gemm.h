// SPDX-License-Identifier: Apache-2.0
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "nn/large_buffer.h"

namespace calligraphy::nn::bf16 {

/// bfloat16 matrix products for inference on CPUs with AVX512_BF16 (`vdpbf16ps`: 32 products of
/// bf16 pairs summed into 16 fp32 lanes per instruction, twice the fp32 FMA's work). Operands
/// are rounded to bf16 (round to nearest even), products are accumulated in fp32.
///
/// `vdpbf16ps` multiplies *pairs* along the inner dimension K, so both operands are stored as
/// 32-bit words each holding two bf16 values: element k in the low half, k + 1 in the high half
/// (K is padded to even with a zero). The left operand A (M × K) is kept by rows ("pair rows":
/// word [r][p] holds A[r][2p], A[r][2p+1]) and each word is broadcast; the right operand B
/// (K × N) is kept in panels of 32 columns ("pair panels": word [panel][p][j] holds
/// B[2p][32·panel + j], B[2p+1][…]), read 32 columns at a time.
///
/// Results are a function of the operands alone: the summation order is fixed per element
/// whatever the thread count or the blocking of the work.

using WordBuffer = std::vector<std::uint32_t, LargeBufferAllocator<std::uint32_t>>;

/// Columns of B per pair panel (two 16-lane vectors).
inline constexpr int kPanelColumns = 32;

/// Whether this CPU can run the bf16 kernels (AVX512F, BW, VL and BF16).
bool cpuSupported();

/// A (M × K) as pair rows. `a` is M × K row-major with row stride lda, or, with `transposed`,
/// K × M (A = aᵀ) with row stride lda. Returns the number of pairs per row, (K + 1) / 2.
int packRows(const float* a, int lda, bool transposed, int m, int k, WordBuffer& packed);

/// B (K × N) as pair panels. `b` is K × N row-major with row stride ldb, or, with `transposed`,
/// N × K (B = bᵀ) with row stride ldb.
void packPanels(const float* b, int ldb, bool transposed, int k, int n, WordBuffer& packed);

/// Where multiply() puts each finished element of A · B, and what it does to it on the way:
/// a layer's bias, its ReLU and its output layout ride on the product's one store instead of
/// passes of their own over memory. In this order: C's old value (accumulate), rowBias[r],
/// columnBias[j], then max(0, ·) (relu) — each a single fp32 operation, so the result is the
/// same to the bit as the product followed by those passes.
struct ProductStore {
    float* c = nullptr;
    int ldc = 0;                        ///< the distance between rows of C
    bool accumulate = false;            ///< C = A · B + C (else C = A · B)
    const float* rowBias = nullptr;     ///< M values, one per row, or none
    const float* columnBias = nullptr;  ///< N values, one per column, or none
    bool relu = false;
    /// Columns in runs of `run` (0: no runs): element (r, j) goes to
    /// c + r·ldc + (j / run)·runStride + j % run. A convolution's product has one run per
    /// image (its spatial positions), which lands it straight in the batch's NCHW layout.
    int run = 0;
    std::ptrdiff_t runStride = 0;
};

/// A · B into `store`, for packed A (M × pairs) and packed B (pairs × N). Runs on the
/// engine's threads (fixed decomposition).
void multiply(int m, int n, int pairs, const std::uint32_t* a, const std::uint32_t* b,
              const ProductStore& store);

/// C (M × N, row stride ldc) = A · B + beta · C; beta is 0 or 1.
void multiply(int m, int n, int pairs, const std::uint32_t* a, const std::uint32_t* b, float beta,
              float* c, int ldc);

}  // namespace calligraphy::nn::bf16
