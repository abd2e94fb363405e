# SPDX-License-Identifier: Apache-2.0
# What the command-line tools share: exit codes, --help, errors as one line, the replica list.
find_package(Boost REQUIRED COMPONENTS program_options)

add_library(emo_cli STATIC command_line.cpp)
target_link_libraries(emo_cli PUBLIC emo_core Boost::program_options PRIVATE emo_warnings)
