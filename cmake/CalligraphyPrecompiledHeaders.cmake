# SPDX-License-Identifier: Apache-2.0
# Precompiled headers: the heavy third-party headers parsed once per target instead of once per
# file. Eigen is in 130 of the 310 files, GoogleTest in every test, Qt Widgets in most of ui/;
# parsing them is 1 to 4 s a file, up to half of its compile time (CONTRIBUTING.md, "CI", has the
# figures). ON but in the fuzz preset, which compiles the engine without
# them, so a file that relies on a header it does not include still fails to build there.
option(CALLIGRAPHY_PRECOMPILE_HEADERS "Precompile the heavy third-party headers" ON)

# calligraphy_precompile_headers(<target> <header>…): `#include <header>` precompiled for the
# target's own files.
function(calligraphy_precompile_headers target)
  if(CALLIGRAPHY_PRECOMPILE_HEADERS)
    set(headers ${ARGN})
    list(TRANSFORM headers PREPEND "<")
    list(TRANSFORM headers APPEND ">")
    target_precompile_headers(${target} PRIVATE ${headers})
  endif()
endfunction()

# calligraphy_reuse_precompiled_headers(<target> <from>): the target's files use <from>'s
# precompiled headers (the compile flags and definitions must be the same: the compiler refuses
# another's, and -Winvalid-pch with -Werror makes that a build error, not a silent slowdown).
function(calligraphy_reuse_precompiled_headers target from)
  if(CALLIGRAPHY_PRECOMPILE_HEADERS)
    target_precompile_headers(${target} REUSE_FROM ${from})
  endif()
endfunction()
