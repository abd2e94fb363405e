# SPDX-License-Identifier: Apache-2.0
# The trace readers' libFuzzer target: a separate project, configured with clang by `make fuzz`
# (the main build uses g++, which has no libFuzzer).
#   cmake -S workload/trace/fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ && cmake --build build-fuzz
cmake_minimum_required(VERSION 3.16)
project(emocosim_trace_fuzz LANGUAGES CXX)
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "the fuzz target needs clang (Debian: clang-14 libclang-rt-14-dev)")
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(ZLIB REQUIRED)
get_filename_component(ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../../.. ABSOLUTE)
add_executable(fuzz_trace_readers fuzz_trace_readers.cpp
  ${ROOT}/core/atomic_file.cpp ${ROOT}/core/crc32.cpp ${ROOT}/workload/trace/binary_trace.cpp
  ${ROOT}/workload/trace/csv_trace.cpp ${ROOT}/workload/trace/number_text.cpp ${ROOT}/golden/fp_exp.cpp
  ${ROOT}/golden/emotion_model.cpp)
target_include_directories(fuzz_trace_readers PRIVATE ${ROOT})
target_compile_options(fuzz_trace_readers PRIVATE -g -O1 -ffp-contract=off
                       -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
target_link_options(fuzz_trace_readers PRIVATE -fsanitize=fuzzer,address,undefined)
target_link_libraries(fuzz_trace_readers PRIVATE ZLIB::ZLIB)
