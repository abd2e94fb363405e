# SPDX-License-Identifier: Apache-2.0
# The multicore emotional processor (paper §4.3): Worst Fit partition, pinned workers, periodic
# release, the bit-exact golden model; and the emomulticore tool.
find_package(Boost REQUIRED COMPONENTS program_options)

add_library(emo_multicore STATIC worst_fit.cpp rate_monotonic.cpp core_affinity.cpp blackboard.cpp
                                 multicore_processor.cpp)
target_link_libraries(emo_multicore PUBLIC emo_trace emo_golden Threads::Threads PRIVATE emo_warnings)

add_executable(emomulticore emomulticore_main.cpp)
target_link_libraries(emomulticore PRIVATE emo_multicore emo_workload emo_cli emo_warnings)
set_target_properties(emomulticore PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
