# The control computer's software, the mirror of firmware/. The host stream scheduler: emotions of a cycle -> (replica, lane) queues -> processor input beats, and those beats in the link's encoding.
add_library(emo_host STATIC stream_scheduler.cpp link_stream.cpp cycle_plan.cpp)
target_link_libraries(emo_host PUBLIC emo_core PRIVATE emo_warnings)
