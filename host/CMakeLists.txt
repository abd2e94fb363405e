# SPDX-License-Identifier: Apache-2.0
# The control computer's software, the mirror of firmware/. The host stream scheduler: emotions of a cycle -> (replica, lane) queues -> processor input beats, and those beats in the link's encoding.
add_library(emo_host STATIC stream_scheduler.cpp link_stream.cpp cycle_plan.cpp)
target_link_libraries(emo_host PUBLIC emo_core PRIVATE emo_warnings)

# emosched: the scheduler measured on recorded traces or generated agent cycles (its slot
# utilization for a list of replica counts). build/emosched, where `make traces` calls it.
add_executable(emosched emosched_main.cpp)
target_link_libraries(emosched PRIVATE emo_host emo_agent emo_cli emo_warnings)
set_target_properties(emosched PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
