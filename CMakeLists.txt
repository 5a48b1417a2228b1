# SPDX-License-Identifier: Apache-2.0
cmake_minimum_required(VERSION 3.25)
project(CalligraphyStudio VERSION 0.1.0 LANGUAGES CXX C ASM)

# Configure through CMakePresets.json (release, debug, asan, headless); see CONTRIBUTING.md.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(CALLIGRAPHY_BUILD_UI "Build the Qt studio (ui/ and the GUI half of app/)" ON)
option(CALLIGRAPHY_BUILD_TESTS "Build the GoogleTest suites and the benchmarks" ON)
# Off in the asan preset: its tests never start calligraphy-mpi (Open MPI's own allocations are
# what the leak checker would report), so building it there is compile time for nothing.
option(CALLIGRAPHY_BUILD_MPI "Build calligraphy-mpi (Open MPI) and its test" ON)
option(CALLIGRAPHY_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CALLIGRAPHY_FUZZ "Build only the engine and its libFuzzer harnesses (clang; the fuzz preset)" OFF)
option(CALLIGRAPHY_SANITIZER_FUZZING
  "With CALLIGRAPHY_SANITIZE (clang): also count coverage for libFuzzer and build the harnesses" OFF)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)
include(CalligraphyCompileOptions)
include(CalligraphyPrecompiledHeaders)

# lld where installed (tools/setup.sh installs it): every test executable links the whole
# engine, and relinking them all took GNU ld 40 s in the release build and 87 s in the
# sanitizer build, lld 16 s and 19 s (2026-12-18, 2 cores).
option(CALLIGRAPHY_USE_LLD "Link with lld when it is installed" ON)
find_program(CALLIGRAPHY_LLD NAMES ld.lld)
if(CALLIGRAPHY_USE_LLD AND CALLIGRAPHY_LLD)
  add_link_options(-fuse-ld=lld)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(nlohmann_json 3 REQUIRED)
find_package(ZLIB REQUIRED)
find_package(Threads REQUIRED)

add_subdirectory(engine)
if(CALLIGRAPHY_FUZZ)
  add_subdirectory(tests/fuzz)
  return()
endif()
if(CALLIGRAPHY_SANITIZE AND CALLIGRAPHY_SANITIZER_FUZZING)
  add_subdirectory(tests/fuzz)  # CI's short fuzz run, from the sanitizer build's own engine
endif()
if(CALLIGRAPHY_BUILD_UI)
  find_package(Qt5 5.15 REQUIRED COMPONENTS Core Gui Widgets Charts Svg LinguistTools Test)
  add_subdirectory(translations)
  add_subdirectory(ui)
endif()
add_subdirectory(app)

if(CALLIGRAPHY_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# The manual's generated parts and its checks (docs/cli.md, docs/configuration.md).
include(CalligraphyDocs)

# cmake --install, the engine's CMake package and the Debian package (docs/installing.md).
include(CalligraphyInstall)
