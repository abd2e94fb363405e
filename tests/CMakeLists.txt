# SPDX-License-Identifier: Apache-2.0
include(GoogleTest)
# The tests that inspect emocosim's JSON report parse it (tests/report_json.hpp).
find_package(nlohmann_json 3 REQUIRED)

# The suites' scratch files (::testing::TempDir(), which reads TEST_TMPDIR) go into this build's
# own folder, not /tmp: there the same names, left by another user's or another build's run, would
# be another owner's files or a race.
set(EMO_TEST_TMPDIR ${CMAKE_CURRENT_BINARY_DIR}/tmp)
file(MAKE_DIRECTORY ${EMO_TEST_TMPDIR})

# emo_test(<name> <label> LIBS <libs...> [SLOW <gtest filter>] [REGRESS <gtest filter>]
#          [SLOW_COST <n>] [TIMEOUT <s>] [SOURCES ...] [DEFS ...] [DEPENDS ...])
# One GoogleTest executable tests/<name>.cpp, each test a CTest test labelled <label> (unit, rtl or
# system); the tests that SLOW's filter matches are labelled <label>-slow instead, which
# `ctest -L <label>` and `ctest -L slow` both select (-L takes a regular expression) and
# `ctest -LE slow` leaves out; those REGRESS's filter matches (long ones too) <label>-slow-regress,
# which make regress runs and make test leaves out (-LE 'mutation|regress'). (One label:
# gtest_discover_tests cannot pass a list of labels.) SLOW_COST: the slow tests' CTest COST, so that
# `ctest -j` starts them first (see "The suite's order" below).
function(emo_test name label)
  cmake_parse_arguments(T "" "SLOW;REGRESS;TIMEOUT;SLOW_COST" "LIBS;SOURCES;DEFS;DEPENDS" ${ARGN})
  add_executable(${name} ${name}.cpp ${T_SOURCES})
  # A suite whose streams take EMOCOSIM_SEED (tests/test_seed.hpp) is one `make regress` runs
  # over many seeds; its slow tests stay out of it.
  file(READ ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp source)
  if(source MATCHES "#include \"tests/test_seed.hpp\"" AND NOT T_SLOW AND NOT T_REGRESS)
    set_property(GLOBAL APPEND PROPERTY EMO_RANDOMIZED_SUITES "${name} $<TARGET_FILE:${name}>")
  endif()
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main emo_warnings)
  # A test's own code is mostly assertions and set-up (the work it drives lives in the libraries,
  # built at the build type's level): in a Release build, -Og compiles it sooner than -O2 or -O3
  # and the suite runs as fast (docs/results.md, "The build").
  target_compile_options(${name} PRIVATE $<$<CONFIG:Release>:-Og>)
  if(T_DEFS)
    target_compile_definitions(${name} PRIVATE ${T_DEFS})
  endif()
  if(T_DEPENDS)
    add_dependencies(${name} ${T_DEPENDS})
  endif()
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  set(env ENVIRONMENT TEST_TMPDIR=${EMO_TEST_TMPDIR})
  # The gtest filters: POSITIVE[-NEGATIVE], patterns separated by ':'.
  set(special ${T_SLOW} ${T_REGRESS})
  list(JOIN special ":" plain)
  if(NOT plain)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${T_TIMEOUT} LABELS ${label} ${env})
    return()
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "-${plain}"
    PROPERTIES TIMEOUT ${T_TIMEOUT} LABELS ${label} ${env})
  if(T_SLOW)
    set(slow_filter "${T_SLOW}")
    if(T_REGRESS)
      string(APPEND slow_filter "-${T_REGRESS}")
    endif()
    if(NOT T_SLOW_COST)
      set(T_SLOW_COST 0)
    endif()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "${slow_filter}"
      PROPERTIES TIMEOUT ${T_TIMEOUT} LABELS ${label}-slow COST ${T_SLOW_COST} ${env})
  endif()
  if(T_REGRESS)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "${T_REGRESS}"
      PROPERTIES TIMEOUT ${T_TIMEOUT} LABELS ${label}-slow-regress ${env})
  endif()
endfunction()

# The RTL lints clean with -Wall and its waivers, every top without and with --assert and as
# synthesis reads it (-DSYNTHESIS); the processor at 1, 8 and 16 replicas (Replicas sets only
# widths; `make -C build rtl_lint` lints every built count). Lint only, no build.
add_test(NAME rtl_lint COMMAND ${PROJECT_SOURCE_DIR}/hdl/lint.sh 1 8 16)
set_tests_properties(rtl_lint PROPERTIES LABELS rtl TIMEOUT 300)

# Synthesis (docs/design.md §11), with the Yosys that make deps installs into the build's
# tools/yosys: the whole RTL elaborates (read, hierarchy -check, proc; no latches, the parameter
# table memories); the units as Yosys reads them give the correctly rounded results on their
# cycles; and the smallest unit maps to cells on both targets (no latches, no unmapped memory)
# with every stage within the depth budget.
# The full make synth stays out of the suite.
find_program(EMO_NODE NAMES node nodejs)
set(emo_yosys_env "NODE=${EMO_NODE}" "EMO_YOSYS_DIR=${CMAKE_BINARY_DIR}/tools/yosys")
add_test(NAME rtl_yosys_elaborate COMMAND ${PROJECT_SOURCE_DIR}/synth/elaborate.sh)
add_test(NAME rtl_yosys_reads_units
  COMMAND ${PROJECT_SOURCE_DIR}/synth/check_read.py fp_addsub fp_mul fp_div)
set(emo_synth_unit_dir ${CMAKE_CURRENT_BINARY_DIR}/synth_unit)
add_test(NAME rtl_yosys_synth_unit
  COMMAND sh -c "${PROJECT_SOURCE_DIR}/synth/synth.sh ${emo_synth_unit_dir} fp_mul && ${PROJECT_SOURCE_DIR}/synth/report.py --check-mapped ${emo_synth_unit_dir}/fp_mul.intel.json && ${PROJECT_SOURCE_DIR}/synth/report.py --check-mapped ${emo_synth_unit_dir}/fp_mul.lut6.json && ${PROJECT_SOURCE_DIR}/synth/report.py --check-depth ${emo_synth_unit_dir}/fp_mul.lut6.json")
set_tests_properties(rtl_yosys_elaborate rtl_yosys_reads_units rtl_yosys_synth_unit PROPERTIES
  LABELS rtl TIMEOUT 900 ENVIRONMENT "${emo_yosys_env}")

# The house: every path the sources and documents name exists and every design.md citation names
# a section that does (tests/check_docs.py); every C and C++ source is clang-formatted.
add_test(NAME docs_paths COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/check_docs.py ${PROJECT_SOURCE_DIR})
add_test(NAME format_check COMMAND ${PROJECT_SOURCE_DIR}/tests/check_format.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(docs_paths format_check PROPERTIES LABELS unit)

# The mutation checks, run by `make regress` and left out of `make test` (-LE mutation): each
# builds mutants in a scratch copy of the tree and fails when one survives its tests.
add_test(NAME firmware_mutations COMMAND ${PROJECT_SOURCE_DIR}/tests/firmware_mutations.sh)
add_test(NAME rtl_lane_lock_mutation COMMAND ${PROJECT_SOURCE_DIR}/tests/rtl_lane_lock_mutation.sh)
# Four RTL mutants, each wrong result's diagnosis required to name the mutated unit (or lane).
add_test(NAME rtl_diagnosis_mutation COMMAND ${PROJECT_SOURCE_DIR}/tests/rtl_diagnosis_mutation.sh)
set_tests_properties(firmware_mutations rtl_lane_lock_mutation rtl_diagnosis_mutation PROPERTIES LABELS mutation
  TIMEOUT 3600 RUN_SERIAL TRUE)

# The command-line tools' shared helper: exit codes, error lines, --help, the replica list.
emo_test(test_command_line unit LIBS emo_cli)

# The bit-exact unit models against MPFR, and the exhaustive exp check (all 2^32 inputs).
emo_test(test_fp_golden unit LIBS emo_reference emo_tb)
emo_test(test_exp_exhaustive unit LIBS emo_reference SLOW "*" SLOW_COST 15 TIMEOUT 1800)
# The committed exp tables (RTL package and C++ include) are what the generator makes now.
add_test(NAME exp_tables_up_to_date
  COMMAND sh -c "$<TARGET_FILE:gen_exp_tables> fp_exp_tables_pkg.sv fp_exp_tables.inc && cmp fp_exp_tables_pkg.sv ${PROJECT_SOURCE_DIR}/hdl/fp_exp_tables_pkg.sv && cmp fp_exp_tables.inc ${PROJECT_SOURCE_DIR}/golden/fp_exp_tables.inc"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(exp_tables_up_to_date PROPERTIES LABELS unit)
emo_test(test_emotion_golden unit LIBS emo_tb)
# The vectorised kernel on every Highway target this CPU runs: its exp against fp_exp on all 2^32
# inputs, its states against the scalar model on edge cases and on every committed trace. The
# all-inputs exp check on the target dispatched to here is make test's (unit-slow); on the other
# targets, make regress's (unit-slow-regress).
emo_test(test_vector_kernel unit LIBS emo_golden emo_trace
  SLOW "VectorExp.EqualsTheScalarModelOnAllInputsOnTheDispatchedTarget"
  REGRESS "VectorExp.EqualsTheScalarModelOnAllInputsOnEveryOtherTarget"
  SLOW_COST 25 TIMEOUT 1800 DEFS EMOCOSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The golden emotion model against eqs. 2-4 in double precision, written in the test from
# docs/design.md, within a rounding-error bound, on sweeps that tell the formula from its slips.
emo_test(test_emotion_formula unit LIBS emo_golden)

# The Verilated units and emotion modules: latencies cycle by cycle, bit-exact results, stalls.
emo_test(test_fp_units_rtl rtl LIBS emo_tb)
emo_test(test_emo_rtl rtl LIBS emo_tb TIMEOUT 1200)
# The diagnosis of a wrong result: the replay's stage taps equal the golden model's, an injected
# wrong tap is named by its unit, the scoreboard explains its first wrong results.
emo_test(test_mismatch_diagnosis rtl LIBS emo_tb)
# The RTL's assertions fire on an overflowing and an underflowing FIFO and stay quiet on legal
# traffic; links only the two FIFO models, not the processors.
emo_test(test_rtl_assertions rtl LIBS emo_rtl)

# Traces, the stream scheduler and the agent simulator. The replay tests read the committed
# workload/traces/ and workload/trace/fuzz/corpus/ and run build/emotrace and build/emosched.
emo_test(test_trace_formats unit LIBS emo_trace)
emo_test(test_trace_replay unit LIBS emo_agent emo_host
  SOURCES ${PROJECT_SOURCE_DIR}/workload/trace/fuzz/fuzz_trace_readers.cpp
  DEFS EMOCOSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" EMOTRACE_PATH="$<TARGET_FILE:emotrace>"
       EMOSCHED_PATH="$<TARGET_FILE:emosched>"
  DEPENDS emotrace emosched)
# The committed results of the hand-made edge cases recomputed by the golden model and emotrace,
# byte for byte, and held to eqs. 2-4.
emo_test(test_committed_results unit LIBS emo_trace emo_golden
  DEFS EMOCOSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" EMOTRACE_PATH="$<TARGET_FILE:emotrace>"
  DEPENDS emotrace)
emo_test(test_scheduler_stream unit LIBS emo_agent emo_host DEFS EMOCOSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
emo_test(test_agent_simulator unit LIBS emo_agent DEFS EMOCOSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The Nios II firmware against a fake register file.
emo_test(test_firmware unit LIBS emo_firmware emo_core)

# The link stream: packed by the CC, parsed back by the stream engine.
emo_test(test_link_stream unit LIBS emo_cosim emo_agent)

# The platform's components on their own: the fault injector, the cycle checker.
emo_test(test_platform_components unit LIBS emo_cosim emo_workload
  DEFS EMO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The platform end to end, the link timing, fault reports and emocosim's command line. The
# full-size Stratix III / Ethernet cycle is make regress's; make test holds its ceiling on a
# quarter of the cycle.
emo_test(test_cosim system LIBS emo_cosim emo_workload nlohmann_json::nlohmann_json SLOW "CosimFullSize.*:CosimQuarterSize.*"
  REGRESS "CosimFullSize.ComplexRelaxedOnStratix3EthernetIsLinkBoundAt40" SLOW_COST 50 TIMEOUT 1200
  DEFS EMO_SOURCE_DIR="${PROJECT_SOURCE_DIR}" EMOCOSIM_BINARY="$<TARGET_FILE:emocosim>"
       EMOTRACE_BINARY="$<TARGET_FILE:emotrace>"
  DEPENDS emocosim emotrace)

# The compact stream through emocosim: the same results as the paper's form and the golden model's.
emo_test(test_compact_stream system LIBS emo_core nlohmann_json::nlohmann_json
  DEFS EMO_SOURCE_DIR="${PROJECT_SOURCE_DIR}" EMOCOSIM_BINARY="$<TARGET_FILE:emocosim>"
       EMOTRACE_BINARY="$<TARGET_FILE:emotrace>"
  DEPENDS emocosim emotrace)

# The tools on bad input and failed runs: one line, exit 2 or 1, no output left behind.
emo_test(test_bad_input system LIBS emo_trace nlohmann_json::nlohmann_json
  DEFS EMO_SOURCE_DIR="${PROJECT_SOURCE_DIR}" EMOCOSIM_BINARY="$<TARGET_FILE:emocosim>"
       EMOTRACE_BINARY="$<TARGET_FILE:emotrace>" EMOSCHED_BINARY="$<TARGET_FILE:emosched>"
       EMOSWEEP_BINARY="$<TARGET_FILE:emosweep>"
  DEPENDS emocosim emotrace emosched emosweep)

# Waveform dumps read back: the shipped views, the 131-cycle latency, windows.
# A wrong result through the platform: diagnosed in the report and the JSON, its window dumped for
# the views, its replay command run.
emo_test(test_triage system LIBS emo_tb nlohmann_json::nlohmann_json
  DEFS EMO_SOURCE_DIR="${PROJECT_SOURCE_DIR}" EMOCOSIM_BINARY="$<TARGET_FILE:emocosim>"
  DEPENDS emocosim)
emo_test(test_waves system LIBS emo_tb TIMEOUT 600
  DEFS EMO_SOURCE_DIR="${PROJECT_SOURCE_DIR}" EMOCOSIM_BINARY="$<TARGET_FILE:emocosim>"
  DEPENDS emocosim)

# The platform comparison's logic, the replica sweep's ceilings and a small sweep run, and the
# multicore emotional processor.
emo_test(test_report_verdicts unit LIBS emo_comparison)
# emocosim's JSON report read back: reports of earlier versions, every kind of malformed one.
emo_test(test_cosim_json unit LIBS emo_comparison)
emo_test(test_sweep_ceilings unit LIBS emo_sweep)
emo_test(test_sweep_points system LIBS emo_sweep emo_comparison TIMEOUT 600
  DEFS EMOCOSIM_BINARY="$<TARGET_FILE:emocosim>" EMOSWEEP_BINARY="$<TARGET_FILE:emosweep>"
       EMOREPORT_BINARY="$<TARGET_FILE:emoreport>"
  DEPENDS emocosim emosweep emoreport)
emo_test(test_multicore_processor system LIBS emo_multicore emo_workload TIMEOUT 600
  DEFS EMO_SOURCE_DIR="${PROJECT_SOURCE_DIR}" EMOCOSIM_BINARY="$<TARGET_FILE:emocosim>"
       EMOMULTICORE_BINARY="$<TARGET_FILE:emomulticore>"
  DEPENDS emocosim emomulticore)

# make regress's tool on a stand-in suite.
emo_test(test_regress system LIBS emo_warnings
  DEFS EMOREGRESS_BINARY="$<TARGET_FILE:emoregress>" STAND_IN_SUITE="${CMAKE_CURRENT_SOURCE_DIR}/regress_stand_in_suite.sh"
  DEPENDS emoregress)

# The Slurm launcher for real: a single-node Slurm started on this machine (tests/slurm/
# single_node.sh, slurm-wlm and munge installed by make test's deps-test; as root, or as any other
# user with every daemon running as that user), a QUICK sweep and the QUICK report through it
# against the local launcher's figures, failing tasks, a refused submission, emoregress's seeds as
# array tasks. Its own cluster's daemons are stopped by pid however it ends. Where the machine
# cannot host a cluster (no munge or Slurm, no free port, slurmd stopped for want of cgroups) it
# exits 77 with the reason in one line, and CTest reports it skipped.
add_test(NAME slurm_launcher
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm/test_slurm_launcher.sh $<TARGET_FILE:emosweep> $<TARGET_FILE:emoreport>
          $<TARGET_FILE:emoregress> $<TARGET_FILE:emocosim>)
set_tests_properties(slurm_launcher PROPERTIES LABELS system-slurm TIMEOUT 300 SKIP_RETURN_CODE 77)

# The include graph runs with the data flow: no folder reaches up for a contract.
add_test(NAME layering COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.cmake)
set_tests_properties(layering PROPERTIES LABELS unit)

# The randomized suites, one "name path" a line, for emoregress (make regress).
get_property(randomized GLOBAL PROPERTY EMO_RANDOMIZED_SUITES)
list(JOIN randomized "\n" randomized_text)
file(GENERATE OUTPUT ${PROJECT_BINARY_DIR}/randomized_suites.txt CONTENT "${randomized_text}\n")

# The suite's order: `ctest -j` starts tests in descending COST (a relative weight), and a fresh
# build has no record of earlier runs (CTestCostData.txt), so the long tests are weighted here:
# started first, they run beside the hundreds of short ones instead of after them.
set_tests_properties(slurm_launcher rtl_yosys_reads_units PROPERTIES COST 90)
set_tests_properties(rtl_lint PROPERTIES COST 40)
set_tests_properties(rtl_yosys_synth_unit format_check PROPERTIES COST 15)
set_tests_properties(rtl_yosys_elaborate PROPERTIES COST 8)
