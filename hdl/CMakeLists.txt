# Verilated models of the RTL. Each top is its own class (V<module>) in one library.
set(FP_PACKAGES
  ${CMAKE_CURRENT_SOURCE_DIR}/fp_pkg.sv
  ${CMAKE_CURRENT_SOURCE_DIR}/fp_exp_tables_pkg.sv
  ${CMAKE_CURRENT_SOURCE_DIR}/fp_pipe.sv)
set(EMO_VERILATOR_ARGS -O3 --x-assign fast --x-initial fast -Wall -Wno-UNUSEDPARAM
    -Wno-UNUSEDSIGNAL -I${CMAKE_CURRENT_SOURCE_DIR})

add_library(emo_rtl_units STATIC)
foreach(unit fp_addsub fp_mul fp_div fp_exp)
  verilate(emo_rtl_units
    PREFIX V${unit}
    TOP_MODULE ${unit}
    SOURCES ${FP_PACKAGES} ${CMAKE_CURRENT_SOURCE_DIR}/${unit}.sv
    VERILATOR_ARGS ${EMO_VERILATOR_ARGS})
endforeach()
target_link_libraries(emo_rtl_units PUBLIC Threads::Threads)
