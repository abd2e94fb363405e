# SPDX-License-Identifier: Apache-2.0
# Recorded agent traces: the binary format, the CSV contract, the results CSV and their digest.
find_package(ZLIB REQUIRED)

add_library(emo_trace STATIC binary_trace.cpp csv_trace.cpp number_text.cpp trace_cycles.cpp)
target_link_libraries(emo_trace PUBLIC emo_core emo_golden ZLIB::ZLIB PRIVATE emo_warnings)
