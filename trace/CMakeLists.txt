# Recorded agent traces: the binary format, the CSV contract, the results CSV and their digest.
find_package(ZLIB REQUIRED)

add_library(emo_trace STATIC atomic_file.cpp binary_trace.cpp csv_trace.cpp number_text.cpp)
target_include_directories(emo_trace PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(emo_trace PUBLIC emo_golden ZLIB::ZLIB)
target_compile_options(emo_trace PRIVATE -Wall -Wextra)
