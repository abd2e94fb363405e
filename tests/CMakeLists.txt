include(GoogleTest)

# The RTL lints clean with -Wall and its waivers, every built top with and without --assert
# (lint only: no build needed; under a minute for the 12 default replica counts).
add_test(NAME rtl_lint COMMAND ${PROJECT_SOURCE_DIR}/hdl/lint.sh ${EMO_PROCESSOR_REPLICAS})
set_tests_properties(rtl_lint PROPERTIES LABELS rtl TIMEOUT 300)

add_executable(test_fp_golden test_fp_golden.cpp)
target_link_libraries(test_fp_golden PRIVATE emo_reference emo_tb GTest::gtest_main)
gtest_discover_tests(test_fp_golden DISCOVERY_TIMEOUT 60)

add_executable(test_exp_exhaustive test_exp_exhaustive.cpp)
target_link_libraries(test_exp_exhaustive PRIVATE emo_reference GTest::gtest_main)
gtest_discover_tests(test_exp_exhaustive DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 1800)

add_executable(test_fp_units_rtl test_fp_units_rtl.cpp)
target_link_libraries(test_fp_units_rtl PRIVATE emo_tb GTest::gtest_main)
gtest_discover_tests(test_fp_units_rtl DISCOVERY_TIMEOUT 60)

# The committed exp tables (RTL package and C++ include) are what the generator makes now.
add_test(NAME exp_tables_up_to_date
  COMMAND sh -c "$<TARGET_FILE:gen_exp_tables> fp_exp_tables_pkg.sv fp_exp_tables.inc && cmp fp_exp_tables_pkg.sv ${PROJECT_SOURCE_DIR}/hdl/fp_exp_tables_pkg.sv && cmp fp_exp_tables.inc ${PROJECT_SOURCE_DIR}/golden/fp_exp_tables.inc"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

# The RTL's assertions fire on an overflowing and an underflowing FIFO and stay quiet on legal
# traffic; links only the two FIFO models, not the processors.
add_executable(test_rtl_assertions test_rtl_assertions.cpp)
target_link_libraries(test_rtl_assertions PRIVATE emo_rtl_fifo GTest::gtest_main)
target_compile_options(test_rtl_assertions PRIVATE -Wall)
gtest_discover_tests(test_rtl_assertions DISCOVERY_TIMEOUT 60 PROPERTIES LABELS rtl)

add_executable(test_emo_rtl test_emo_rtl.cpp)
target_link_libraries(test_emo_rtl PRIVATE emo_tb GTest::gtest_main)
gtest_discover_tests(test_emo_rtl DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 1200)

add_executable(test_emotion_golden test_emotion_golden.cpp)
target_link_libraries(test_emotion_golden PRIVATE emo_tb GTest::gtest_main)
gtest_discover_tests(test_emotion_golden DISCOVERY_TIMEOUT 60)

# Traces, the stream scheduler and the agent simulator (issue 4). The replay tests read the
# committed traces/ and trace/fuzz/corpus/ and run build/emotrace.
add_executable(test_trace_formats test_trace_formats.cpp)
target_link_libraries(test_trace_formats PRIVATE emo_trace GTest::gtest_main)
gtest_discover_tests(test_trace_formats DISCOVERY_TIMEOUT 60)
add_executable(test_trace_replay test_trace_replay.cpp ${PROJECT_SOURCE_DIR}/trace/fuzz/fuzz_trace_readers.cpp)
target_link_libraries(test_trace_replay PRIVATE emo_agent emo_scheduler GTest::gtest_main)
target_compile_definitions(test_trace_replay PRIVATE EMOCOSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           EMOTRACE_PATH="$<TARGET_FILE:emotrace>")
add_dependencies(test_trace_replay emotrace)
gtest_discover_tests(test_trace_replay DISCOVERY_TIMEOUT 60)
add_executable(test_scheduler_stream test_scheduler_stream.cpp)
target_link_libraries(test_scheduler_stream PRIVATE emo_agent emo_scheduler GTest::gtest_main)
target_compile_definitions(test_scheduler_stream PRIVATE EMOCOSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_scheduler_stream DISCOVERY_TIMEOUT 60)
add_executable(test_agent_simulator test_agent_simulator.cpp)
target_link_libraries(test_agent_simulator PRIVATE emo_agent GTest::gtest_main)
target_compile_definitions(test_agent_simulator PRIVATE EMOCOSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_agent_simulator DISCOVERY_TIMEOUT 60)

# The Nios II firmware against a fake register file (issue 5).
add_executable(test_firmware test_firmware.cpp)
target_link_libraries(test_firmware PRIVATE emo_firmware GTest::gtest_main)
target_compile_options(test_firmware PRIVATE -Wall -Wextra)
gtest_discover_tests(test_firmware DISCOVERY_TIMEOUT 60)

# The platform end to end, the link timing, fault reports and emocosim's command line (issue 5).
# The link stream: packed by the CC, parsed back by the stream engine (issues 4 and 7).
add_executable(test_link_stream test_link_stream.cpp)
target_link_libraries(test_link_stream PRIVATE emo_cosim emo_agent GTest::gtest_main)
gtest_discover_tests(test_link_stream DISCOVERY_TIMEOUT 60)

add_executable(test_cosim test_cosim.cpp)
target_link_libraries(test_cosim PRIVATE emo_cosim emo_agent GTest::gtest_main)
target_compile_definitions(test_cosim PRIVATE EMO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  EMOCOSIM_BINARY="$<TARGET_FILE:emocosim>" EMOTRACE_BINARY="$<TARGET_FILE:emotrace>")
add_dependencies(test_cosim emocosim emotrace)
gtest_discover_tests(test_cosim DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 1200)

# Waveform dumps read back: the shipped views, the 131-cycle latency, windows (issue 6).
add_executable(test_waves test_waves.cpp)
target_link_libraries(test_waves PRIVATE emo_tb GTest::gtest_main)
# cosim/platform_probe.hpp names the platform's probe words in the dump.
target_include_directories(test_waves PRIVATE ${PROJECT_SOURCE_DIR}/cosim)
target_compile_definitions(test_waves PRIVATE EMO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  EMOCOSIM_BINARY="$<TARGET_FILE:emocosim>")
add_dependencies(test_waves emocosim)
gtest_discover_tests(test_waves DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# The platform comparison's logic, the replica sweep's ceilings and a small sweep run, and the
# multicore emotional processor (issue 7).
add_executable(test_report_verdicts test_report_verdicts.cpp)
target_link_libraries(test_report_verdicts PRIVATE emo_comparison GTest::gtest_main)
gtest_discover_tests(test_report_verdicts DISCOVERY_TIMEOUT 60)
add_executable(test_sweep_ceilings test_sweep_ceilings.cpp)
target_link_libraries(test_sweep_ceilings PRIVATE emo_sweep GTest::gtest_main)
gtest_discover_tests(test_sweep_ceilings DISCOVERY_TIMEOUT 60)
add_executable(test_sweep_points test_sweep_points.cpp)
target_link_libraries(test_sweep_points PRIVATE emo_sweep GTest::gtest_main)
target_compile_definitions(test_sweep_points PRIVATE EMOCOSIM_BINARY="$<TARGET_FILE:emocosim>")
add_dependencies(test_sweep_points emocosim)
gtest_discover_tests(test_sweep_points DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
add_executable(test_multicore_processor test_multicore_processor.cpp)
target_link_libraries(test_multicore_processor PRIVATE emo_multicore emo_agent GTest::gtest_main)
target_compile_definitions(test_multicore_processor PRIVATE EMO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  EMOCOSIM_BINARY="$<TARGET_FILE:emocosim>" EMOMULTICORE_BINARY="$<TARGET_FILE:emomulticore>")
add_dependencies(test_multicore_processor emocosim emomulticore)
gtest_discover_tests(test_multicore_processor DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
