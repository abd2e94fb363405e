# SPDX-License-Identifier: Apache-2.0
# The agent simulator (scenarios, character, methods, the closed loop) and the emotrace tool.
find_package(Boost REQUIRED COMPONENTS program_options)

# The shipped character is compiled in, so the tool works from any directory.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/default_character.ini EMO_DEFAULT_CHARACTER_TEXT)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS default_character.ini)
configure_file(default_character.inc.in ${CMAKE_CURRENT_BINARY_DIR}/default_character.inc @ONLY)

add_library(emo_agent STATIC character.cpp problem_methods.cpp agent_simulator.cpp)
target_include_directories(emo_agent PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(emo_agent PUBLIC emo_trace emo_paper PRIVATE emo_warnings)

add_executable(emotrace emotrace_main.cpp)
target_link_libraries(emotrace PRIVATE emo_agent emo_cli emo_warnings)
# build/emotrace, where the README and `make traces` call it.
set_target_properties(emotrace PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
