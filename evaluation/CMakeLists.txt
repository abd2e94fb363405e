# The paper's questions answered by measurement (issue 7): the platform comparison (emoreport)
# and the replica sweep (emosweep), both driving emocosim runs as parallel child processes.
# emoreport and emosweep run build/emocosim; `make build` builds it beside them.
find_package(Boost REQUIRED COMPONENTS program_options)

# The comparison: verdicts, the paper's claims, tables, figure, the multicore column, and the
# child-process pool and emocosim JSON reader both tools share. No SystemC in it.
add_library(emo_comparison STATIC
  job_pool.cpp cosim_json.cpp machine_info.cpp scenario_verdict.cpp paper_claims.cpp comparison_table.cpp
  comparison_figure.cpp multicore_capacity.cpp)
target_include_directories(emo_comparison PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(emo_comparison PUBLIC emo_agent emo_multicore Boost::boost)
target_compile_options(emo_comparison PRIVATE -Wall -Wextra)

# The sweep's ceilings and plan need the platform presets (Fmax tables, link rates) of emo_cosim.
add_library(emo_sweep STATIC sweep_ceilings.cpp sweep_plan.cpp sweep_results.cpp)
target_include_directories(emo_sweep PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(emo_sweep PUBLIC emo_comparison emo_cosim)
target_compile_options(emo_sweep PRIVATE -Wall -Wextra)

add_executable(emoreport emoreport_main.cpp)
target_link_libraries(emoreport PRIVATE emo_comparison Boost::program_options)
target_compile_options(emoreport PRIVATE -Wall -Wextra)

add_executable(emosweep emosweep_main.cpp)
target_link_libraries(emosweep PRIVATE emo_sweep Boost::program_options)
target_compile_options(emosweep PRIVATE -Wall -Wextra)

set_target_properties(emoreport emosweep PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
