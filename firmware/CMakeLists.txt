# SPDX-License-Identifier: Apache-2.0
# The Nios II firmware as a static library: linked into the co-simulation, where the HAL turns
# its register accesses into TLM transactions, and into the unit tests against a fake register
# file. Built as strict C99, as it would be for the Nios II, with every warning an error.
add_library(emo_firmware STATIC emo_firmware.c)
set_target_properties(emo_firmware PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(emo_firmware PRIVATE -Wall -Wextra -Wpedantic -Werror)
