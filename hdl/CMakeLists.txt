# Verilated models of the RTL: each top is its own class (V<module>, or V<module>_r<R> for the
# processor with R replicas), all in one library so the Verilator runtime is linked once.
set(RTL_SOURCES
  fp_pkg.sv fp_exp_tables_pkg.sv emo_pkg.sv fp_pipe.sv fp_addsub.sv fp_mul.sv fp_div.sv fp_exp.sv
  emo_tanh.sv emo_tanh_param.sv emo_contribution.sv emo_operator.sv emo_fifo.sv emo_processor.sv)
list(TRANSFORM RTL_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
set(EMO_VERILATOR_ARGS -O3 --x-assign fast --x-initial fast -Wall -Wno-UNUSEDPARAM
    -Wno-UNUSEDSIGNAL -Wno-PINCONNECTEMPTY)

# Replica counts built as processor models: every count up to the largest device (8), and the
# what-if points beyond it up to 16 that the sweep visits. The suite tests 1, 2, 4, 7, 8 and 16.
# Each model takes about a minute to compile on one core; add counts here if you need them.
set(EMO_PROCESSOR_REPLICAS 1 2 3 4 5 6 7 8 10 12 14 16 CACHE STRING
    "Replica counts to build emo_processor for")

add_library(emo_rtl STATIC)
# Every model can dump FST waveforms on request (verilated/wave_dump.hpp); it costs nothing until opened.
foreach(top fp_addsub fp_mul fp_div fp_exp emo_tanh emo_tanh_param emo_contribution emo_operator)
  verilate(emo_rtl PREFIX V${top} TOP_MODULE ${top} SOURCES ${RTL_SOURCES} TRACE_FST
    VERILATOR_ARGS ${EMO_VERILATOR_ARGS})
endforeach()
# The processor is simulated inside verilated/sv/emo_processor_probe, which adds the platform's activity
# to the dump and leaves emo_processor itself untouched.
foreach(replicas ${EMO_PROCESSOR_REPLICAS})
  verilate(emo_rtl PREFIX Vemo_processor_r${replicas} TOP_MODULE emo_processor_probe
    SOURCES ${RTL_SOURCES} ${PROJECT_SOURCE_DIR}/verilated/sv/emo_processor_probe.sv TRACE_FST
    VERILATOR_ARGS ${EMO_VERILATOR_ARGS} -GReplicas=${replicas})
endforeach()
target_link_libraries(emo_rtl PUBLIC Threads::Threads)
# The Verilator runtime's and the generated models' headers are not ours: included as system
# headers, so that our targets' warnings (emo_warnings) speak only of our code.
get_target_property(emo_rtl_includes emo_rtl INTERFACE_INCLUDE_DIRECTORIES)
set_property(TARGET emo_rtl PROPERTY INTERFACE_SYSTEM_INCLUDE_DIRECTORIES ${emo_rtl_includes})
