# SPDX-License-Identifier: Apache-2.0
# The paper's questions answered by measurement: the platform comparison (emoreport)
# and the replica sweep (emosweep), both driving emocosim runs as parallel child processes.
# emoreport and emosweep run build/emocosim; `make build` builds it beside them.
find_package(Boost REQUIRED COMPONENTS program_options)
find_package(nlohmann_json 3 REQUIRED)
add_subdirectory(jobs)

# The comparison: verdicts, the paper's claims, tables, figure, the multicore column, and the
# gnuplot figure and emocosim JSON reader both tools share. No SystemC in it.
add_library(emo_comparison STATIC
  cosim_json.cpp scenario_verdict.cpp comparison_table.cpp comparison_figure.cpp gnuplot_figure.cpp
  multicore_capacity.cpp)
target_link_libraries(emo_comparison PUBLIC emo_jobs emo_workload emo_paper emo_multicore Boost::boost
  Boost::program_options PRIVATE emo_warnings)
# emocosim's JSON report read back (cosim_json.cpp).
target_link_libraries(emo_comparison PRIVATE nlohmann_json::nlohmann_json)

# The sweep's ceilings and plan read the paper's device and link tables (emo_paper), not the platform.
add_library(emo_sweep STATIC sweep_ceilings.cpp sweep_plan.cpp sweep_results.cpp)
target_link_libraries(emo_sweep PUBLIC emo_comparison emo_paper PRIVATE emo_warnings)

add_executable(emoreport emoreport_main.cpp)
target_link_libraries(emoreport PRIVATE emo_comparison emo_cli emo_warnings)

add_executable(emosweep emosweep_main.cpp)
target_link_libraries(emosweep PRIVATE emo_sweep emo_cli emo_warnings)

# The randomized suites over many seeds (make regress): the same child-process pool, and nothing
# of the comparison's.
add_executable(emoregress emoregress_main.cpp)
target_link_libraries(emoregress PRIVATE emo_jobs emo_cli emo_warnings)

set_target_properties(emoreport emosweep emoregress PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
