// The RTL of emo_processor and its units, one path a line, packages first, then every module.
// Paths are relative to the repository root: run a tool from there, e.g.
//   verilator --lint-only -Wall -Ihdl hdl/lint_waivers.vlt -f hdl/files.f --top-module emo_processor
// (-Ihdl finds the include files). hdl/CMakeLists.txt reads this list (lines that are not //
// comments or blank), so the build, hdl/lint.sh, synth/ and any simulator see the same files;
// simulation adds the bound cover points of hdl/emo_processor_cover.sv, synthesis reads this list
// alone with SYNTHESIS defined (docs/design.md, "Synthesis").
// No comment may follow a path on its line.
hdl/fp_pkg.sv
hdl/fp_exp_tables_pkg.sv
hdl/emo_pkg.sv
hdl/fp_pipe.sv
hdl/fp_class_cover.sv
hdl/fp_round_cover.sv
hdl/fp_round.sv
hdl/fp_addsub.sv
hdl/fp_mul.sv
hdl/fp_div.sv
hdl/fp_exp.sv
hdl/emo_tanh.sv
hdl/emo_tanh_param.sv
hdl/emo_contribution.sv
hdl/emo_operator.sv
hdl/emo_fifo.sv
hdl/emo_param_ram.sv
hdl/emo_param_table.sv
hdl/emo_processor.sv
