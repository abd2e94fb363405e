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
# gives the same results on the same cycles (verilated/processor_driver.hpp). A model's own C++
# (the processor around the shared operator block below) grows a little with its replica count;
# add counts here if you want a model of their own.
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
    VERILATOR_ARGS ${EMO_VERILATOR_ARGS} ${cover_args} OPT_SLOW -O0)
endforeach()
# The processor is simulated inside verilated/sv/emo_processor_probe, which adds the platform's activity
# to the dump and leaves emo_processor itself untouched.
set(EMO_PROCESSOR_PROBE ${PROJECT_SOURCE_DIR}/verilated/sv/emo_processor_probe.sv)

# The operator as one hierarchy block (docs/design.md §4, "The operator verilated once"): Verilator
# makes one model of emo_operator (--lib-create, as its hierarchical verilation does) and every
# processor model instantiates it through the block's SystemVerilog wrapper, so the operator's
# C++ is generated and compiled once for all replica counts, not once per replica. The coverage
# build keeps the processor flat: its cover points look inside the replicas (the bind file
# below), which a block boundary does not allow.
if(EMO_COVERAGE)
  set(EMO_OPERATOR_BLOCK OFF)
else()
  option(EMO_OPERATOR_BLOCK "Verilate emo_operator once, as a hierarchy block every processor model shares" ON)
endif()
set(EMO_OPERATOR_BLOCK_MODULE "")
if(EMO_OPERATOR_BLOCK)
  set(block_config ${CMAKE_CURRENT_SOURCE_DIR}/operator_block.vlt)
  set(plan_dir ${CMAKE_CURRENT_BINARY_DIR}/operator_block_plan)
  # Verilator's own plan for the block (--hierarchical --make cmake writes only the plan): the
  # name it gives the block and the options that build the block and the models around it.
  file(REMOVE_RECURSE ${plan_dir})
  execute_process(COMMAND ${VERILATOR_BIN} --cc --make cmake --hierarchical --prefix Vplan
      --Mdir ${plan_dir} --top-module emo_processor_probe ${EMO_VERILATOR_ARGS} --trace-fst
      ${block_config} ${RTL_SOURCES} ${EMO_PROCESSOR_PROBE}
    RESULT_VARIABLE plan_rc OUTPUT_VARIABLE plan_out ERROR_VARIABLE plan_out)
  file(GLOB block_args_files ${plan_dir}/*_hierCMakeArgs.f)
  list(REMOVE_ITEM block_args_files ${plan_dir}/Vplan_hierCMakeArgs.f)
  list(LENGTH block_args_files block_count)
  if(plan_rc OR NOT block_count EQUAL 1)
    message(FATAL_ERROR "Verilator's hierarchical plan for emo_operator failed:\n${plan_out}")
  endif()
  # An options file's own lines (before the line of our quoted options) are the hierarchical ones.
  function(emo_hier_options file out)
    file(STRINGS ${file} lines)
    set(options "")
    foreach(line ${lines})
      if(line MATCHES "^\"")
        break()
      endif()
      separate_arguments(words UNIX_COMMAND "${line}")
      list(APPEND options ${words})
    endforeach()
    set(${out} ${options} PARENT_SCOPE)
  endfunction()
  emo_hier_options(${block_args_files} block_options)
  emo_hier_options(${plan_dir}/Vplan_hierCMakeArgs.f model_block_options)
  list(FIND block_options --top-module at)
  math(EXPR at "${at} + 1")
  list(GET block_options ${at} block_module)
  set(block_dir ${CMAKE_CURRENT_BINARY_DIR}/operator_block)
  set(block_args ${EMO_VERILATOR_ARGS} ${block_config} ${block_options})
  verilate(emo_rtl PREFIX V${block_module} TOP_MODULE ${block_module} DIRECTORY ${block_dir}
    SOURCES ${RTL_SOURCES} TRACE_FST VERILATOR_ARGS ${block_args} OPT_SLOW -O0)
  # verilated/ names the block's scope in a dump and its trace entry point after it.
  set(EMO_OPERATOR_BLOCK_MODULE ${block_module})
  # The models read the block's wrapper beside the RTL (cover points, which look inside the
  # replicas, only count in the coverage build: its bind file stays out).
  set(processor_rtl ${RTL_SOURCES} ${EMO_PROCESSOR_PROBE})
  set(processor_sources ${block_dir}/${block_module}.sv ${processor_rtl})
  set(processor_args ${EMO_VERILATOR_ARGS} ${block_config} ${model_block_options})
else()
  set(processor_rtl ${RTL_SOURCES} ${RTL_PROCESSOR_BIND_SOURCES} ${EMO_PROCESSOR_PROBE})
  set(processor_sources ${processor_rtl})
  set(processor_args ${EMO_VERILATOR_ARGS})
endif()
set(EMO_OPERATOR_BLOCK_MODULE ${EMO_OPERATOR_BLOCK_MODULE} PARENT_SCOPE)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/operator_block.vlt)

# What a processor model (and the operator's block) is verilated and compiled with, for
# bench/model_build_time.sh (make bench), which times a build outside the project's.
set(block_text "BLOCK_MODULE=''\n")
if(EMO_OPERATOR_BLOCK)
  string(REPLACE ";" " " text "${block_args}")
  string(REPLACE ";" " " sources_text "${RTL_SOURCES}")
  set(block_text "BLOCK_MODULE='${block_module}'\nBLOCK_ARGS='${text} --trace-fst'\nBLOCK_SOURCES='${sources_text}'\n")
endif()
string(REPLACE ";" " " args_text "${processor_args}")
string(REPLACE ";" " " sources_text "${processor_rtl}")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/processor_model_build.sh
  "VERILATOR_ARGS='${args_text} --trace-fst'\n"
  "RTL_SOURCES='${sources_text}'\n"
  "${block_text}"
  "OPT_SLOW='-O0'\nOPT_TRACE='-O1'\n"
  "CXX='${CMAKE_CXX_COMPILER}'\n"
  "CXXFLAGS='${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_RELEASE} -ffp-contract=off -fno-fast-math -std=c++17'\n")

foreach(replicas ${EMO_PROCESSOR_REPLICAS})
  verilate(emo_rtl PREFIX Vemo_processor_r${replicas} TOP_MODULE emo_processor_probe
    SOURCES ${processor_sources} TRACE_FST
    VERILATOR_ARGS ${processor_args} -GReplicas=${replicas} OPT_SLOW -O0)
  if(EMO_OPERATOR_BLOCK)
    # The block's wrapper is written when the block is verilated: a model is verilated after it.
    add_custom_command(
      OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/CMakeFiles/emo_rtl.dir/Vemo_processor_r${replicas}.dir/Vemo_processor_r${replicas}.cmake
      APPEND DEPENDS ${block_dir}/V${block_module}.cmake)
  endif()
endforeach()
# The same processor with every stage of the units computing on every enabled cycle
# (+define+EMO_UNGATED_STAGES, hdl/fp_pkg.sv): the suite runs it beside the gated model of the same
# replica count and requires the same results on the same cycles, and bench_processor measures
# what the gating saves. Flat: its operator differs from the block's and would need a block of
# its own under the same name.
set(EMO_UNGATED_REPLICAS 4 CACHE STRING "Replica count of the ungated reference processor model")
verilate(emo_rtl PREFIX Vemo_processor_ungated_r${EMO_UNGATED_REPLICAS} TOP_MODULE emo_processor_probe
  SOURCES ${RTL_SOURCES} ${RTL_PROCESSOR_BIND_SOURCES} ${EMO_PROCESSOR_PROBE} TRACE_FST
  VERILATOR_ARGS ${EMO_VERILATOR_ARGS} -GReplicas=${EMO_UNGATED_REPLICAS} +define+EMO_UNGATED_STAGES
  OPT_SLOW -O0)
target_link_libraries(emo_rtl PUBLIC Threads::Threads)
# Verilator sorts a model's C++ into the code that runs every cycle and the code that runs once
# (construction, reset values, the dump's declarations: its __Slow files). The once-only code is
# compiled without optimisation (OPT_SLOW above), and the code that writes a dump's changes at -O1;
# neither changes a run's speed measurably, and both shorten a fresh build (docs/results.md,
# "The build").
#
# emo_compile_models_together(<target>): most of a model's files are small, and compiling one is
# mostly reading the Verilator runtime's headers, so each model's files are compiled as one
# translation unit per kind (every-cycle, dump writer, once-only), as Verilator's own makefile does
# when it builds without parallel jobs (its __ALL.cpp); a file large enough to be worth a compiler
# of its own stays apart. The generated files stay the target's sources (so they are generated
# first) but are compiled only through the group's file, which includes them.
set(EMO_MODEL_FILE_APART_BYTES 524288)
function(emo_compile_models_together target)
  get_target_property(sources ${target} SOURCES)
  set(groups "")
  foreach(source ${sources})
    string(FIND "${source}" "${CMAKE_CURRENT_BINARY_DIR}/" at)
    if(NOT source MATCHES "\\.cpp$" OR NOT at EQUAL 0)
      continue()  # the Verilator runtime's own files
    endif()
    get_filename_component(model_dir ${source} DIRECTORY)
    get_filename_component(model ${model_dir} NAME)
    # The kind and its flags: verilate()'s OPT_SLOW marks the once-only files.
    get_source_file_property(flags ${source} COMPILE_FLAGS)
    if(flags MATCHES "-O0")
      set(kind once)
    elseif(source MATCHES "__Trace__[0-9]+\\.cpp$")
      set(kind dump)
      set(flags "-O1")
    else()
      set(kind every_cycle)
      set(flags "")
    endif()
    set(apart FALSE)
    if(EXISTS ${source})
      file(SIZE ${source} bytes)
      if(bytes GREATER_EQUAL EMO_MODEL_FILE_APART_BYTES)
        set(apart TRUE)
      endif()
    endif()
    if(apart)
      set_property(SOURCE ${source} PROPERTY COMPILE_FLAGS "${flags}")
      continue()
    endif()
    string(MAKE_C_IDENTIFIER "${model}_${kind}" group)
    list(APPEND groups ${group})
    set(group_flags_${group} "${flags}")
    string(APPEND group_text_${group} "#include \"${source}\"\n")
    set_property(SOURCE ${source} PROPERTY HEADER_FILE_ONLY ON)
  endforeach()
  list(REMOVE_DUPLICATES groups)
  foreach(group ${groups})
    set(file ${CMAKE_CURRENT_BINARY_DIR}/models_together/${group}.cpp)
    # Rewritten only when its list changes, so a configure does not recompile the models.
    file(CONFIGURE OUTPUT ${file} CONTENT "${group_text_${group}}" @ONLY)
    target_sources(${target} PRIVATE ${file})
    set_property(SOURCE ${file} PROPERTY COMPILE_FLAGS "${group_flags_${group}}")
  endforeach()
endfunction()

# The assertion tests (tests/test_rtl_assertions.cpp) drive emo_fifo alone, and a copy of it
# whose ready_o and valid_o ignore the level: the overflow and underflow its assertions are there
# to catch (the test links only these two of the library's models); the copy is always verilated
# with --assert (it exists to make the assertions fire).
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

verilate(emo_rtl PREFIX Vemo_fifo TOP_MODULE emo_fifo SOURCES ${RTL_SOURCES}
  VERILATOR_ARGS ${EMO_VERILATOR_ARGS} OPT_SLOW -O0)
verilate(emo_rtl PREFIX Vemo_fifo_unguarded TOP_MODULE emo_fifo SOURCES ${unguarded_fifo}
  VERILATOR_ARGS -O3 --x-assign fast --x-initial fast -fno-reloop -Wall -I${CMAKE_CURRENT_SOURCE_DIR}
  ${EMO_LINT_WAIVERS} ${EMO_ASSERT_ARGS} OPT_SLOW -O0)

emo_compile_models_together(emo_rtl)
# The Verilator runtime's and the generated models' headers are not ours: included as system
# headers, so that our targets' warnings (emo_warnings) speak only of our code.
get_target_property(emo_rtl_includes emo_rtl INTERFACE_INCLUDE_DIRECTORIES)
set_property(TARGET emo_rtl PROPERTY INTERFACE_SYSTEM_INCLUDE_DIRECTORIES ${emo_rtl_includes})

# `cmake --build <dir> --target rtl_lint` lints every built top (CTest runs it as rtl_lint too).
add_custom_target(rtl_lint COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/lint.sh ${EMO_PROCESSOR_REPLICAS}
  COMMENT "Linting the RTL with -Wall and hdl/lint_waivers.vlt" VERBATIM)
