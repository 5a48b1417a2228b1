#include "nn/gemm.h"

#ifdef CALLIGRAPHY_GEMM_OPENBLAS
#include <cblas.h>
#else
#include <Eigen/Core>
#endif

namespace calligraphy::nn {

#ifdef CALLIGRAPHY_GEMM_OPENBLAS

// OpenBLAS picks its kernels for the CPU at run time (Debian builds it with DYNAMIC_ARCH), so
// one binary is fast on AVX-512 and still runs on any x86-64. Its level-3 threads split the
// M and N dimensions, never K, so every element is summed in the same order whatever the
// thread count: results do not depend on it (tested).
void gemm(bool transposeA, bool transposeB, int m, int n, int k, float alpha, const float* a,
          int lda, const float* b, int ldb, float beta, float* c, int ldc) {
    cblas_sgemm(CblasRowMajor, transposeA ? CblasTrans : CblasNoTrans,
                transposeB ? CblasTrans : CblasNoTrans, m, n, k, alpha, a, lda, b, ldb, beta, c,
                ldc);
}

const char* gemmBackend() {
    return "openblas";
}

#else

namespace {
using Matrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using ConstMap = Eigen::Map<const Matrix, 0, Eigen::OuterStride<> >;
using Map = Eigen::Map<Matrix, 0, Eigen::OuterStride<> >;
}  // namespace

void gemm(bool transposeA, bool transposeB, int m, int n, int k, float alpha, const float* a,
          int lda, const float* b, int ldb, float beta, float* c, int ldc) {
    const ConstMap A(a, transposeA ? k : m, transposeA ? m : k, Eigen::OuterStride<>(lda));
    const ConstMap B(b, transposeB ? n : k, transposeB ? k : n, Eigen::OuterStride<>(ldb));
    Map C(c, m, n, Eigen::OuterStride<>(ldc));
    if (beta == 0.0f) {
        C.setZero();
    } else if (beta != 1.0f) {
        C *= beta;
    }
    if (transposeA && transposeB) {
        C.noalias() += alpha * A.transpose() * B.transpose();
    } else if (transposeA) {
        C.noalias() += alpha * A.transpose() * B;
    } else if (transposeB) {
        C.noalias() += alpha * A * B.transpose();
    } else {
        C.noalias() += alpha * A * B;
    }
}

const char* gemmBackend() {
    return "eigen";
}

#endif

}  // namespace calligraphy::nn
