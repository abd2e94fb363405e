# SPDX-License-Identifier: Apache-2.0
# The SystemC TLM-2.0 platform model around the Verilated emotion processor, and emocosim.
find_library(SYSTEMC_LIBRARY systemc REQUIRED)
find_package(Boost REQUIRED COMPONENTS program_options)
find_package(nlohmann_json 3 REQUIRED)

add_library(emo_cosim STATIC
  stream_format.cpp link.cpp avalon_interconnect.cpp onchip_ram.cpp mailbox.cpp
  stream_engine.cpp result_engine.cpp sys_regs.cpp table_port.cpp processor_model.cpp nios_cpu.cpp host_memory.cpp
  fault_injector.cpp cycle_checker.cpp platform_probe_sampler.cpp
  host_cc.cpp latency_check.cpp platform.cpp report.cpp mismatch_triage.cpp)
target_link_libraries(emo_cosim PUBLIC emo_tb emo_verilated emo_host emo_trace emo_paper emo_firmware
                      ${SYSTEMC_LIBRARY} Boost::boost PRIVATE emo_warnings)
# The report's JSON (report.cpp).
target_link_libraries(emo_cosim PRIVATE nlohmann_json::nlohmann_json)

add_executable(emocosim emocosim_main.cpp)
target_link_libraries(emocosim PRIVATE emo_cosim emo_workload emo_cli emo_warnings)
set_target_properties(emocosim PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
