# SPDX-License-Identifier: Apache-2.0
# A program of someone else's that uses the installed engine: find_package(CalligraphyEngine)
# and one target, calligraphy::engine (or a module alone, e.g. calligraphy::evaluation).
#
#   cmake --install build/release --prefix /tmp/calligraphy
#   cmake -S examples -B /tmp/example-build -DCMAKE_PREFIX_PATH=/tmp/calligraphy
#   cmake --build /tmp/example-build
#   /tmp/example-build/score_stroke MODELS/heng.cae some-stroke.png
#
# tests/package/ builds and runs it against a fresh install in CTest (label `package`).
cmake_minimum_required(VERSION 3.25)
project(CalligraphyEngineExample LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(CalligraphyEngine 0.1 REQUIRED)

add_executable(score_stroke score_stroke.cpp)
target_link_libraries(score_stroke PRIVATE calligraphy::engine)
