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
