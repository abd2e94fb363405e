add_executable(bench_fp_units bench_fp_units.cpp)
target_link_libraries(bench_fp_units PRIVATE emo_tb emo_reference benchmark::benchmark)
