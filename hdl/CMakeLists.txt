# Verilated models of the RTL: each top is its own class (V<module>, or V<module>_r<R> for the
# processor with R replicas), all in one library so the Verilator runtime is linked once.
set(RTL_SOURCES
  fp_pkg.sv fp_exp_tables_pkg.sv emo_pkg.sv fp_pipe.sv fp_addsub.sv fp_mul.sv fp_div.sv fp_exp.sv
  emo_tanh.sv emo_tanh_param.sv emo_contribution.sv emo_operator.sv emo_fifo.sv emo_processor.sv)
list(TRANSFORM RTL_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
set(EMO_VERILATOR_ARGS -O3 --x-assign fast --x-initial fast -Wall -Wno-UNUSEDPARAM
    -Wno-UNUSEDSIGNAL -Wno-PINCONNECTEMPTY)

# Replica counts built as processor models; the suite tests each.
set(EMO_PROCESSOR_REPLICAS 1 2 4 7 8 CACHE STRING "Replica counts to build emo_processor for")

add_library(emo_rtl STATIC)
foreach(top fp_addsub fp_mul fp_div fp_exp emo_tanh emo_tanh_param emo_contribution emo_operator)
  verilate(emo_rtl PREFIX V${top} TOP_MODULE ${top} SOURCES ${RTL_SOURCES}
    VERILATOR_ARGS ${EMO_VERILATOR_ARGS})
endforeach()
foreach(replicas ${EMO_PROCESSOR_REPLICAS})
  verilate(emo_rtl PREFIX Vemo_processor_r${replicas} TOP_MODULE emo_processor
    SOURCES ${RTL_SOURCES}
    VERILATOR_ARGS ${EMO_VERILATOR_ARGS} -GReplicas=${replicas})
endforeach()
target_link_libraries(emo_rtl PUBLIC Threads::Threads)
