# The host stream scheduler: emotions of a cycle -> (replica, lane) queues -> processor input beats, and those beats in the link's encoding.
add_library(emo_scheduler STATIC stream_scheduler.cpp link_stream.cpp)
target_include_directories(emo_scheduler PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(emo_scheduler PUBLIC emo_trace)
target_compile_options(emo_scheduler PRIVATE -Wall -Wextra)
