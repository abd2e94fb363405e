# SPDX-License-Identifier: Apache-2.0
# Verilated models of the RTL: each top is its own class (V<module>, or V<module>_r<R> for the
# processor with R replicas), all in one library so the Verilator runtime is linked once.
# The RTL file list is hdl/files.f (paths relative to the repository root), shared with
# hdl/lint.sh and any other tool; a line that is blank or starts with // is not a path.
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/files.f RTL_SOURCES ENCODING UTF-8 REGEX "^[ \t]*[^/ \t]")
list(TRANSFORM RTL_SOURCES STRIP)
list(TRANSFORM RTL_SOURCES PREPEND ${PROJECT_SOURCE_DIR}/)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/files.f)
# Simulation adds the cover points bound into emo_processor, which look inside its replicas
# (docs/design.md §11, "Assertions in synthesis"); synthesis reads hdl/files.f alone.
set(RTL_PROCESSOR_BIND_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/emo_processor_cover.sv)
# Every model is verilated with -Wall and the lint waivers (before the sources, as Verilator needs
# them), so a new warning fails the build; hdl/lint.sh lints the same tops the same way.
set(EMO_LINT_WAIVERS ${CMAKE_CURRENT_SOURCE_DIR}/lint_waivers.vlt)
set(EMO_ASSERT_ARGS --assert ${CMAKE_CURRENT_SOURCE_DIR}/lint_waivers_assert.vlt)
# -fno-reloop: Verilator 5.006's loop rerolling drops the declaration of its loop variable in the
# sampled-value copies that --assert adds to a processor of 6 or more replicas (the C++ does not
# compile); without rerolling the copies are plain assignments.
# -I: the sources include hdl/emo_assert.svh and hdl/fp_unit_latencies.svh.
set(EMO_VERILATOR_ARGS -O3 --x-assign fast --x-initial fast -fno-reloop -Wall
    -I${CMAKE_CURRENT_SOURCE_DIR} ${EMO_LINT_WAIVERS})
# The RTL's assertions (emo_fifo, emo_operator, emo_processor) are checked in every simulation;
# a failing one prints its name and aborts the run. Measured cost: a few per cent of simulation
# time at most (docs/design.md §10, "Lint and assertions"). --assert also checks unique/priority cases.
option(EMO_RTL_ASSERT "Verilate the RTL's SystemVerilog assertions into the models (--assert)" ON)
if(EMO_RTL_ASSERT)
  list(APPEND EMO_VERILATOR_ARGS ${EMO_ASSERT_ARGS})
endif()

# A coverage build (EMO_COVERAGE, `make coverage`) adds line, toggle and cover-point coverage to every
# model. The units' own cover points (operand classes, rounding, the exp clamp) go only into the
# units verilated alone: inside the processor each unit would bring them once per instance, and
# most of them cannot be reached there (the accumulator never sees a NaN, say).
set(EMO_UNIT_COVER_ARGS "")
if(EMO_COVERAGE)
  list(APPEND EMO_VERILATOR_ARGS --coverage)
  set(EMO_UNIT_COVER_ARGS +define+EMO_COVER_UNITS)
endif()

# Replica counts built as processor models: the devices' own (Stratix III 7, Stratix IV 8), the
# size classes 1, 2, 4 and 16, so that every count from 1 to 16 runs: a count without a model of
# its own runs on the smallest larger one with the replicas beyond it idle, which the suite proves
# gives the same results on the same cycles (verilated/processor_driver.hpp). A model's C++ grows
# with its replica count, so fewer, well-chosen models are most of what a fresh build saves; add
# counts here if you want a model of their own.
set(EMO_PROCESSOR_REPLICAS 1 2 4 7 8 16 CACHE STRING
    "Replica counts to build emo_processor models for (any count up to the largest runs)")
list(SORT EMO_PROCESSOR_REPLICAS COMPARE NATURAL)

add_library(emo_rtl STATIC)
# Every model can dump FST waveforms on request (verilated/wave_dump.hpp); it costs nothing until opened.
foreach(top fp_addsub fp_mul fp_div fp_exp emo_tanh emo_tanh_param emo_contribution emo_operator)
  set(cover_args "")
  if(top MATCHES "^fp_")
    set(cover_args ${EMO_UNIT_COVER_ARGS})
  endif()
  verilate(emo_rtl PREFIX V${top} TOP_MODULE ${top} SOURCES ${RTL_SOURCES} TRACE_FST
    VERILATOR_ARGS ${EMO_VERILATOR_ARGS} ${cover_args})
endforeach()
# The processor is simulated inside verilated/sv/emo_processor_probe, which adds the platform's activity
# to the dump and leaves emo_processor itself untouched.
# What a processor model is verilated and compiled with, for bench/model_build_time.sh (make bench),
# which times one model's build outside the project's.
string(REPLACE ";" " " emo_verilator_args_text "${EMO_VERILATOR_ARGS}")
string(REPLACE ";" " " emo_rtl_sources_text "${RTL_SOURCES}")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/processor_model_build.sh
  "VERILATOR_ARGS='${emo_verilator_args_text} --trace-fst'\n"
  "RTL_SOURCES='${emo_rtl_sources_text} ${RTL_PROCESSOR_BIND_SOURCES} ${PROJECT_SOURCE_DIR}/verilated/sv/emo_processor_probe.sv'\n"
  "CXX='${CMAKE_CXX_COMPILER}'\n"
  "CXXFLAGS='${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_RELEASE} -ffp-contract=off -fno-fast-math -std=c++17'\n")

foreach(replicas ${EMO_PROCESSOR_REPLICAS})
  verilate(emo_rtl PREFIX Vemo_processor_r${replicas} TOP_MODULE emo_processor_probe
    SOURCES ${RTL_SOURCES} ${RTL_PROCESSOR_BIND_SOURCES}
    ${PROJECT_SOURCE_DIR}/verilated/sv/emo_processor_probe.sv TRACE_FST
    VERILATOR_ARGS ${EMO_VERILATOR_ARGS} -GReplicas=${replicas})
endforeach()
# The same processor with every stage of the units computing on every enabled cycle
# (+define+EMO_UNGATED_STAGES, hdl/fp_pkg.sv): the suite runs it beside the gated model of the same
# replica count and requires the same results on the same cycles, and bench_processor measures
# what the gating saves.
set(EMO_UNGATED_REPLICAS 4 CACHE STRING "Replica count of the ungated reference processor model")
verilate(emo_rtl PREFIX Vemo_processor_ungated_r${EMO_UNGATED_REPLICAS} TOP_MODULE emo_processor_probe
  SOURCES ${RTL_SOURCES} ${RTL_PROCESSOR_BIND_SOURCES}
    ${PROJECT_SOURCE_DIR}/verilated/sv/emo_processor_probe.sv TRACE_FST
  VERILATOR_ARGS ${EMO_VERILATOR_ARGS} -GReplicas=${EMO_UNGATED_REPLICAS} +define+EMO_UNGATED_STAGES)
target_link_libraries(emo_rtl PUBLIC Threads::Threads)
# The Verilator runtime's and the generated models' headers are not ours: included as system
# headers, so that our targets' warnings (emo_warnings) speak only of our code.
get_target_property(emo_rtl_includes emo_rtl INTERFACE_INCLUDE_DIRECTORIES)
set_property(TARGET emo_rtl PROPERTY INTERFACE_SYSTEM_INCLUDE_DIRECTORIES ${emo_rtl_includes})

# The assertion tests (tests/test_rtl_assertions.cpp) drive emo_fifo alone, and a copy of it
# whose ready_o and valid_o ignore the level: the overflow and underflow its assertions are there
# to catch. They live in a library of their own, so that the test builds without the processor
# models; the copy is always verilated with --assert (it exists to make the assertions fire).
set(fifo_source ${CMAKE_CURRENT_SOURCE_DIR}/emo_fifo.sv)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${fifo_source})
file(READ ${fifo_source} fifo_text)
set(unguarded_text "${fifo_text}")
foreach(guard "ready_o = en_i && (level_q != LevelWidth'(Depth))"
              "valid_o = en_i && (level_q != '0)")
  string(FIND "${unguarded_text}" "assign ${guard}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "hdl/emo_fifo.sv no longer has `assign ${guard}`: update the unguarded "
                        "copy in hdl/CMakeLists.txt")
  endif()
  string(REGEX REPLACE " &&.*" "" unguarded "${guard}")
  string(REPLACE "assign ${guard}" "assign ${unguarded}" unguarded_text "${unguarded_text}")
endforeach()
# Same file name as the original (Verilator wants module and file names to match).
set(unguarded_fifo ${CMAKE_CURRENT_BINARY_DIR}/unguarded_fifo/emo_fifo.sv)
set(old_text "")
if(EXISTS ${unguarded_fifo})
  file(READ ${unguarded_fifo} old_text)
endif()
if(NOT old_text STREQUAL unguarded_text)
  file(WRITE ${unguarded_fifo} "${unguarded_text}")
endif()

add_library(emo_rtl_fifo STATIC)
verilate(emo_rtl_fifo PREFIX Vemo_fifo TOP_MODULE emo_fifo SOURCES ${RTL_SOURCES}
  VERILATOR_ARGS ${EMO_VERILATOR_ARGS})
verilate(emo_rtl_fifo PREFIX Vemo_fifo_unguarded TOP_MODULE emo_fifo SOURCES ${unguarded_fifo}
  VERILATOR_ARGS -O3 --x-assign fast --x-initial fast -fno-reloop -Wall -I${CMAKE_CURRENT_SOURCE_DIR}
  ${EMO_LINT_WAIVERS} ${EMO_ASSERT_ARGS})
target_link_libraries(emo_rtl_fifo PUBLIC Threads::Threads)
get_target_property(emo_rtl_fifo_includes emo_rtl_fifo INTERFACE_INCLUDE_DIRECTORIES)
set_property(TARGET emo_rtl_fifo PROPERTY INTERFACE_SYSTEM_INCLUDE_DIRECTORIES ${emo_rtl_fifo_includes})

# `cmake --build <dir> --target rtl_lint` lints every built top (CTest runs it as rtl_lint too).
add_custom_target(rtl_lint COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/lint.sh ${EMO_PROCESSOR_REPLICAS}
  COMMENT "Linting the RTL with -Wall and hdl/lint_waivers.vlt" VERBATIM)
