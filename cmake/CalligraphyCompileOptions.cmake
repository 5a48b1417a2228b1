# SPDX-License-Identifier: Apache-2.0
# Warning and sanitizer flags for the project's own targets (never for third-party code).
add_library(calligraphy_compile_options INTERFACE)
target_compile_options(calligraphy_compile_options INTERFACE
  -Wall -Wextra -Wpedantic -Werror -Wshadow -Wnon-virtual-dtor -Wold-style-cast -Wcast-align
  -Wformat=2 -Wimplicit-fallthrough)

if(CALLIGRAPHY_SANITIZE)
  target_compile_options(calligraphy_compile_options INTERFACE
    -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(calligraphy_compile_options INTERFACE -fsanitize=address,undefined)
endif()

# The asan preset: libFuzzer's edge counters too (no comparison tracing, which would slow the
# sanitizer tests most), so that CI's short fuzz run links the harnesses against this build's
# engine instead of compiling it a third time (tools/fuzz.sh, FUZZ_TREE=asan). The fuzz preset
# keeps the full instrumentation for long runs.
if(CALLIGRAPHY_SANITIZE AND CALLIGRAPHY_SANITIZER_FUZZING)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "CALLIGRAPHY_SANITIZER_FUZZING needs clang (libFuzzer)")
  endif()
  target_compile_options(calligraphy_compile_options INTERFACE
    -fsanitize-coverage=inline-8bit-counters,pc-table)
endif()

if(CALLIGRAPHY_FUZZ)
  # The engine is instrumented for coverage and checked; the harnesses add libFuzzer's main.
  target_compile_options(calligraphy_compile_options INTERFACE
    -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(calligraphy_compile_options INTERFACE -fsanitize=address,undefined)
endif()

# Applies the project's options to a target of its own.
function(calligraphy_target target)
  target_link_libraries(${target} PRIVATE $<BUILD_INTERFACE:calligraphy_compile_options>)
endfunction()
