// SPDX-License-Identifier: Apache-2.0
// Constants of the exp unit's algorithm, shared by the RTL (hdl/fp_exp_tables_pkg.sv) and the
// bit-exact model. Both files are written by golden/tools/gen_exp_tables from MPFR; a test
// regenerates them and fails when the committed copies differ.
#pragma once

#include <array>
#include <cstdint>

#include "golden/fp_exp_layout.hpp"

namespace emo::exp_tables {

#include "golden/fp_exp_tables.inc"

}  // namespace emo::exp_tables
