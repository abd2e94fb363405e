# SPDX-License-Identifier: Apache-2.0
# The paper's facts as data: Table 4's scenarios (with Tables 2 and 3), Tables 7/8's devices, the
# links and Table 9's capacities, the latencies of Table 5 and section 4.2.1, and the text's claims
# that the report checks. No SystemC, no RTL: any tool may read a table.
add_library(emo_paper STATIC scenario.cpp platform_presets.cpp paper_claims.cpp)
target_link_libraries(emo_paper PRIVATE emo_warnings)
