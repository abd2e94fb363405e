# SPDX-License-Identifier: Apache-2.0
# The workload: the agent that produces attention cycles, and the recorded traces that hold them
# (workload/traces/ is their committed data).
add_subdirectory(trace)
add_subdirectory(agent)

# "A trace file or a scenario -> attention cycles", for every tool and test.
add_library(emo_workload STATIC workload_source.cpp)
target_link_libraries(emo_workload PUBLIC emo_agent emo_trace emo_paper PRIVATE emo_warnings)
