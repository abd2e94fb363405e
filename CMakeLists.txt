# SPDX-License-Identifier: Apache-2.0
cmake_minimum_required(VERSION 3.16)
project(emocosim LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# Bit-exactness rests on every binary32 operation being a separately rounded IEEE-754 operation:
# no fused multiply-add contraction and no fast-math anywhere in the project.
add_compile_options(-ffp-contract=off -fno-fast-math)

find_package(verilator 5 REQUIRED HINTS /usr/share/verilator)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(Threads REQUIRED)
find_library(MPFR_LIBRARY mpfr REQUIRED)
find_library(GMP_LIBRARY gmp REQUIRED)

# Rebuilds (a touched source, a re-verilated model whose C++ did not change) come from ccache.
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

enable_testing()

# `make coverage` (tests/coverage.sh) configures a build of its own with EMO_COVERAGE: the Verilated
# models with Verilator's line, toggle and cover-point coverage (hdl/CMakeLists.txt), each model
# writing its counts when it goes (verilated/coverage.hpp), and gcov on firmware/ and cosim/.
# Every executable links gcov's runtime, since any of them may pull in an instrumented library.
option(EMO_COVERAGE "Build for coverage: Verilated models with --coverage, gcov on firmware/ and cosim/" OFF)
if(EMO_COVERAGE)
  add_compile_definitions(EMO_COVERAGE)
  add_link_options(--coverage)
endif()

# One include root: every project header is included by where it lives ("core/beat.hpp").
include_directories(${PROJECT_SOURCE_DIR})

# The warnings every target of ours builds with (the Verilated models' generated code aside).
add_library(emo_warnings INTERFACE)
target_compile_options(emo_warnings INTERFACE -Wall -Wextra)

# In the order data flows: the ground floor and the paper's facts, the command-line tools' shared
# helper, the golden model, the RTL and its C++ face, the workload, the host, the firmware, the
# platform, and what measures them.
add_subdirectory(core)
add_subdirectory(paper)
add_subdirectory(cli)
add_subdirectory(golden)
add_subdirectory(hdl)
add_subdirectory(verilated)
add_subdirectory(tb)
add_subdirectory(workload)
add_subdirectory(host)
add_subdirectory(firmware)
add_subdirectory(cosim)
add_subdirectory(multicore)
add_subdirectory(evaluation)
add_subdirectory(tests)
add_subdirectory(bench)

# Our libraries of several files are compiled a few files to a translation unit (CMake's unity
# build): most of each file's compile is reading SystemC, TLM and the standard library, so fewer
# translation units build sooner (docs/results.md, "The build"). Not in a coverage build (gcov counts
# by object file); never the vectorised kernel, which Highway compiles once per target by
# including itself, nor the stream format, which the link-stream test links without SystemC, nor
# the latency check, which drives Verilated models directly (the Verilator runtime's headers read
# after SystemC's expect SystemC's names in the global namespace).
if(NOT EMO_COVERAGE)
  set_target_properties(emo_cosim emo_comparison emo_sweep emo_jobs emo_golden emo_reference
    emo_paper emo_verilated emo_tb emo_multicore emo_trace emo_agent emo_host emo_core
    PROPERTIES UNITY_BUILD ON)
  set_source_files_properties(golden/vector_kernel.cpp TARGET_DIRECTORY emo_golden
    PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
  set_source_files_properties(cosim/stream_format.cpp cosim/latency_check.cpp TARGET_DIRECTORY emo_cosim
    PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
endif()

# The tools' command lines, reports, tables, figures and job launchers run once a run, and their
# speed is not a run's: in a Release build they are compiled at -Og, which compiles them sooner
# than -O3. The work they drive (the golden model, the platform, the models, the scheduler, the
# agent simulator) stays at the build type's level (docs/results.md, "The build").
foreach(target emocosim emoreport emosweep emoregress emotrace emosched emomulticore emo_accuracy
               emo_cli emo_comparison emo_sweep emo_jobs)
  target_compile_options(${target} PRIVATE $<$<CONFIG:Release>:-Og>)
endforeach()

if(EMO_COVERAGE)
  foreach(target emo_firmware emo_cosim emocosim)
    target_compile_options(${target} PRIVATE --coverage)
  endforeach()
endif()
