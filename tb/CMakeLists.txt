# SPDX-License-Identifier: Apache-2.0
# Verification aids: operand and contribution classes, emotion streams, stall patterns, the
# scoreboard and the result checker around it, the VCD reader, the latency probe, and the
# diagnosis of a wrong result with the one-emotion replay it compares.
add_library(emo_tb STATIC operand_classes.cpp emotion_stream.cpp contribution_classes.cpp scoreboard.cpp
  vcd_reader.cpp result_checker.cpp mismatch_diagnosis.cpp emotion_replay.cpp)
target_link_libraries(emo_tb PUBLIC emo_verilated emo_golden emo_host PRIVATE emo_warnings)
