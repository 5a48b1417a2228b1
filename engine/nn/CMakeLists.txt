# SPDX-License-Identifier: Apache-2.0
calligraphy_engine_module(SOURCES
  activation.cpp
  activations.cpp
  adam.cpp
  batch_chunks.cpp
  bf16_convolution.cpp
  bf16_gemm.cpp
  bf16_implicit_product.cpp
  bf16_transposed_convolution.cpp
  conv2d.cpp
  conv_transpose2d.cpp
  dense.cpp
  gemm.cpp
  im2col.cpp
  im2col_avx512.cpp
  initialization.cpp
  large_buffer.cpp
  loss.cpp
  network_codec.cpp
  precision.cpp
  sequential.cpp
  tensor.cpp
  PUBLIC core
  PRIVATE_HEADERS bf16_implicit_product.h bf16_simd.h im2col_avx512.h
)

# The GEMM backend (nn/gemm.cpp). OpenBLAS: Debian's libopenblas0-pthread, with run-time CPU
# dispatch; Eigen: portable, compiled for the baseline x86-64 ISA. See docs/performance.md.
set(CALLIGRAPHY_GEMM "openblas" CACHE STRING "Matrix-product backend of the network: openblas or eigen")
set_property(CACHE CALLIGRAPHY_GEMM PROPERTY STRINGS openblas eigen)
if(CALLIGRAPHY_GEMM STREQUAL "openblas")
  find_path(OPENBLAS_INCLUDE_DIR cblas.h PATHS /usr/include/x86_64-linux-gnu/openblas-pthread
            /usr/include/openblas NO_DEFAULT_PATH)
  find_library(OPENBLAS_LIBRARY NAMES openblas PATHS /usr/lib/x86_64-linux-gnu/openblas-pthread)
  if(NOT OPENBLAS_INCLUDE_DIR OR NOT OPENBLAS_LIBRARY)
    message(FATAL_ERROR "CALLIGRAPHY_GEMM=openblas needs libopenblas-dev (tools/setup.sh installs it)")
  endif()
  # A system include: its cblas.h uses C99 _Complex, which clang warns about in C++.
  set_source_files_properties(gemm.cpp PROPERTIES
    COMPILE_DEFINITIONS CALLIGRAPHY_GEMM_OPENBLAS COMPILE_OPTIONS "-isystem;${OPENBLAS_INCLUDE_DIR}")
  target_link_libraries(calligraphy_nn PRIVATE ${OPENBLAS_LIBRARY})
else()
  target_link_libraries(calligraphy_nn PRIVATE Eigen3::Eigen)
endif()
