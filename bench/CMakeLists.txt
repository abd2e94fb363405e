# SPDX-License-Identifier: Apache-2.0
add_executable(bench_fp_units bench_fp_units.cpp)
target_link_libraries(bench_fp_units PRIVATE emo_tb emo_reference benchmark::benchmark emo_warnings)

add_executable(bench_emotion bench_emotion.cpp)
target_link_libraries(bench_emotion PRIVATE emo_tb benchmark::benchmark emo_warnings)

add_executable(bench_scheduler bench_scheduler.cpp)
target_link_libraries(bench_scheduler PRIVATE emo_agent emo_host benchmark::benchmark emo_warnings)

add_executable(bench_platform bench_platform.cpp)
target_link_libraries(bench_platform PRIVATE emo_cosim emo_workload emo_warnings)

add_executable(bench_waves bench_waves.cpp)
target_link_libraries(bench_waves PRIVATE emo_tb emo_warnings)

# The multicore emotional processor beside the paper's i7-980X figures.
add_executable(bench_multicore bench_multicore.cpp)
target_link_libraries(bench_multicore PRIVATE emo_multicore emo_workload emo_warnings)

# The Verilated processor's cost per replica-cycle, busy and bubble, beside the golden model's.
add_executable(bench_processor bench_processor.cpp)
target_link_libraries(bench_processor PRIVATE emo_tb emo_warnings)
