// SPDX-License-Identifier: Apache-2.0
#pragma once

namespace calligraphy::nn {

/// C = alpha · op(A) · op(B) + beta · C for row-major float matrices, where op(X) is X or Xᵀ:
/// op(A) is M×K, op(B) is K×N, C is M×N; lda/ldb/ldc are the row strides as stored.
/// Every matrix product of the network goes through here, so the backend is one choice:
/// OpenBLAS (cblas_sgemm, run-time CPU dispatch) or Eigen (see gemm.cpp). Runs on the engine's
/// threads (parallelFor) with a fixed decomposition: results never depend on the thread count.
void gemm(bool transposeA, bool transposeB, int m, int n, int k, float alpha, const float* a,
          int lda, const float* b, int ldb, float beta, float* c, int ldc);

/// Chooses the BLAS kernels for this CPU (OpenBLAS: its AVX-512 "SkylakeX" kernels where the CPU
/// has them, or CALLIGRAPHY_BLAS_CORETYPE; see gemm.cpp for why) — the engine's one piece of
/// process-wide set-up. Call it once at start-up, from main() before any other thread exists
/// and before anything calls a BLAS routine (app/main.cpp and tests/support/test_main.cpp do).
/// It briefly sets OPENBLAS_CORETYPE and restores it. Idempotent; with the Eigen backend it does
/// nothing. The first gemm() calls it too, so a program that forgets gets the same kernels, but
/// then at a moment it does not choose.
void initialiseBlas();

/// The backend's name, for benchmarks and reports: "openblas <its kernels>" (e.g. "openblas
/// SkylakeX") or "eigen".
const char* gemmBackend();

}  // namespace calligraphy::nn
