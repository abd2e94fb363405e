# Verilator testbench support: harnesses that drive the Verilated RTL, and operand generators.
add_library(emo_tb STATIC operand_classes.cpp)
target_include_directories(emo_tb PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(emo_tb PUBLIC emo_golden emo_rtl_units)
target_compile_options(emo_tb PRIVATE -Wall -Wextra)
