# SPDX-License-Identifier: Apache-2.0
# The ground floor: the vocabulary every part shares (contributions, attention cycles, CRC-32, byte
# order, digests, atomic output files) and the contracts between the parts (the processor's beat,
# the link stream layout, the result record, the register map). It depends on nothing of ours.
find_package(ZLIB REQUIRED)

add_library(emo_core STATIC atomic_file.cpp crc32.cpp link_stream_layout.cpp parameter_table.cpp result_record.cpp)
target_link_libraries(emo_core PUBLIC ZLIB::ZLIB PRIVATE emo_warnings)
