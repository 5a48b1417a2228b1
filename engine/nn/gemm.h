#pragma once

namespace calligraphy::nn {

/// C = alpha · op(A) · op(B) + beta · C for row-major float matrices, where op(X) is X or Xᵀ:
/// op(A) is M×K, op(B) is K×N, C is M×N; lda/ldb/ldc are the row strides as stored.
/// Every matrix product of the network goes through here, so the backend is one choice:
/// OpenBLAS (cblas_sgemm, run-time CPU dispatch) or Eigen (see gemm.cpp). Runs on the engine's
/// threads (parallelFor) with a fixed decomposition: results never depend on the thread count.
void gemm(bool transposeA, bool transposeB, int m, int n, int k, float alpha, const float* a,
          int lda, const float* b, int ldb, float beta, float* c, int ldc);

/// The backend's name, for benchmarks and reports: "openblas <its kernels>" (e.g. "openblas
/// SkylakeX") or "eigen".
const char* gemmBackend();

}  // namespace calligraphy::nn
