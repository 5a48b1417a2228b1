// SPDX-License-Identifier: Apache-2.0
#include "nn/gemm.h"

#include <algorithm>
#include <cstddef>

#ifdef CALLIGRAPHY_GEMM_OPENBLAS
#include <cblas.h>

#include <cstdlib>
#include <string>
#else
#include <Eigen/Core>
#endif

#include "core/parallel.h"

namespace calligraphy::nn {

#ifdef CALLIGRAPHY_GEMM_OPENBLAS

// OpenBLAS picks its kernels for the CPU at run time (Debian builds it with DYNAMIC_ARCH), so
// one binary runs on any x86-64 — but Debian 12's OpenBLAS (0.3.21) gives every AMD Zen its AVX2
// "Haswell" kernels, also the Zen 4 and later cores that have AVX-512, and some environments pin
// OPENBLAS_CORETYPE=Haswell (ours does). On our 2-core EPYC the AVX-512 "SkylakeX" sgemm reaches
// 320 GFLOP/s against Haswell's 195: the network scores 1.4× faster. So the engine chooses:
// SkylakeX wherever the CPU has the AVX-512 subsets those kernels use, else OpenBLAS's own
// choice; CALLIGRAPHY_BLAS_CORETYPE (an OpenBLAS core name, e.g. Haswell) overrides both.
// OpenBLAS reads OPENBLAS_CORETYPE in its library constructor, before main() (and OpenCV loads
// it anyway), so the choice is re-made with its own dynamic-arch entry points by
// initialiseBlas(), which main() and the tests' main call first thing — single-threaded, before
// anything has called a BLAS routine. They are weak: an OpenBLAS built without DYNAMIC_ARCH
// keeps its one set of kernels.
extern "C" void gotoblas_dynamic_init(void) __attribute__((weak));
extern "C" void gotoblas_dynamic_quit(void) __attribute__((weak));

namespace {

const char* preferredOpenBlasKernels() {
    if (const char* chosen = std::getenv("CALLIGRAPHY_BLAS_CORETYPE")) {
        return chosen;
    }
    if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512cd") &&
        __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512dq") &&
        __builtin_cpu_supports("avx512vl")) {
        return "SkylakeX";
    }
    return nullptr;
}

bool chooseOpenBlasKernels() {
    const char* preferred = preferredOpenBlasKernels();
    if (preferred == nullptr || gotoblas_dynamic_init == nullptr ||
        gotoblas_dynamic_quit == nullptr) {
        return false;
    }
    const char* pinned = std::getenv("OPENBLAS_CORETYPE");
    const std::string previous = pinned ? pinned : "";
    ::setenv("OPENBLAS_CORETYPE", preferred, 1);
    gotoblas_dynamic_quit();
    gotoblas_dynamic_init();  // an unknown name: OpenBLAS warns and detects the CPU itself
    if (pinned) {
        ::setenv("OPENBLAS_CORETYPE", previous.c_str(), 1);  // child processes see what we saw
    } else {
        ::unsetenv("OPENBLAS_CORETYPE");
    }
    return true;
}

}  // namespace

void initialiseBlas() {
    static const bool chosen = chooseOpenBlasKernels();
    (void)chosen;
}

static void blockGemm(bool transposeA, bool transposeB, int m, int n, int k, float alpha,
                      const float* a, int lda, const float* b, int ldb, float beta, float* c,
                      int ldc) {
    cblas_sgemm(CblasRowMajor, transposeA ? CblasTrans : CblasNoTrans,
                transposeB ? CblasTrans : CblasNoTrans, m, n, k, alpha, a, lda, b, ldb, beta, c,
                ldc);
}

// A row vector times a matrix (a batch of one through a dense layer): sgemv, which streams
// the matrix once, instead of sgemm, which would first copy ("pack") all of it.
static void blockGemv(bool transposeB, int n, int k, float alpha, const float* a, const float* b,
                      int ldb, float beta, float* c) {
    // c (1×n) = a (1×k) · op(B): with B stored n×k (transposed) that is B·aᵀ, else Bᵀ·aᵀ.
    cblas_sgemv(CblasRowMajor, transposeB ? CblasNoTrans : CblasTrans, transposeB ? n : k,
                transposeB ? k : n, alpha, b, ldb, a, 1, beta, c, 1);
}

static void configureBackend() {
    // A program that did not call initialiseBlas() still gets the same kernels (and results).
    initialiseBlas();
    // Our threads, not OpenBLAS's: its own threading changes results with the thread count.
    openblas_set_num_threads(1);
}

const char* gemmBackend() {
    static const std::string name = std::string("openblas ") + openblas_get_corename();
    return name.c_str();
}

#else

namespace {
using Matrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using ConstMap = Eigen::Map<const Matrix, 0, Eigen::OuterStride<> >;
using Map = Eigen::Map<Matrix, 0, Eigen::OuterStride<> >;
}  // namespace

static void blockGemm(bool transposeA, bool transposeB, int m, int n, int k, float alpha,
                      const float* a, int lda, const float* b, int ldb, float beta, float* c,
                      int ldc) {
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

static void blockGemv(bool transposeB, int n, int k, float alpha, const float* a, const float* b,
                      int ldb, float beta, float* c) {
    blockGemm(false, transposeB, 1, n, k, alpha, a, k, b, ldb, beta, c, n);
}

void initialiseBlas() {}

static void configureBackend() {}

const char* gemmBackend() {
    return "eigen";
}

#endif

namespace {
// The product is cut into blocks of rows or columns of C (whichever C has more of), and the
// blocks are spread over the engine's threads. The cut depends only on the shape, never on the
// thread count, and each element of C is summed inside one block, so results are identical
// whatever the thread count. About four blocks (of 16 to 256 lines) keep two cores busy even
// for the small products of a single image.
int blockSize(int extent) {
    const int quarter = (extent + 3) / 4;
    return std::clamp((quarter + 15) / 16 * 16, 16, 256);
}
}  // namespace

void gemm(bool transposeA, bool transposeB, int m, int n, int k, float alpha, const float* a,
          int lda, const float* b, int ldb, float beta, float* c, int ldc) {
    static const bool configured = (configureBackend(), true);
    (void)configured;
    const bool byColumns = n >= m;
    const int extent = byColumns ? n : m;
    const int kBlock = blockSize(extent);
    const int blocks = (extent + kBlock - 1) / kBlock;
    const std::size_t workPerBlock = static_cast<std::size_t>(kBlock) *
                                     static_cast<std::size_t>(byColumns ? m : n) *
                                     static_cast<std::size_t>(k);
    parallelFor(
        static_cast<std::size_t>(blocks),
        [&](std::size_t block) {
            const int first = static_cast<int>(block) * kBlock;
            const int size = std::min(kBlock, extent - first);
            if (byColumns) {
                const float* bBlock =
                    b + (transposeB ? static_cast<std::ptrdiff_t>(first) * ldb : first);
                if (m == 1 && !transposeA) {
                    blockGemv(transposeB, size, k, alpha, a, bBlock, ldb, beta, c + first);
                } else {
                    blockGemm(transposeA, transposeB, m, size, k, alpha, a, lda, bBlock, ldb, beta,
                              c + first, ldc);
                }
            } else {
                const float* aBlock =
                    a + (transposeA ? first : static_cast<std::ptrdiff_t>(first) * lda);
                blockGemm(transposeA, transposeB, size, n, k, alpha, aBlock, lda, b, ldb, beta,
                          c + static_cast<std::ptrdiff_t>(first) * ldc, ldc);
            }
        },
        workPerBlock);
}

}  // namespace calligraphy::nn
