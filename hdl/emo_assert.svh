// SPDX-License-Identifier: Apache-2.0
// The RTL's assertions and cover points, as macros (docs/design.md §11, "Assertions in
// synthesis"): each module states them with these, so that a synthesis read (+define+SYNTHESIS)
// sees none of them and a simulator sees concurrent properties on the module's clock. The same
// idea as lowRISC's prim_assert: one file decides what an assertion becomes.
//
//   `EMO_ASSERT(Name, prop)               assert prop at every posedge clk_i, off while !rst_ni
//   `EMO_ASSERT(Name, prop, clk, disable) the same on another clock or disable condition
//   `EMO_ASSERT_NO_RESET(Name, prop)      assert prop at every posedge clk_i (a module without reset)
//   `EMO_COVER(Name, prop)                cover prop at every posedge clk_i
//
// A macro ends its statement itself: write no semicolon after it.
`ifndef EMO_ASSERT_SVH
`define EMO_ASSERT_SVH

`ifdef SYNTHESIS

`define EMO_ASSERT(__name, __prop, __clk = clk_i, __disable = !rst_ni)
`define EMO_ASSERT_NO_RESET(__name, __prop, __clk = clk_i)
`define EMO_COVER(__name, __prop, __clk = clk_i)

`else

`define EMO_ASSERT(__name, __prop, __clk = clk_i, __disable = !rst_ni) \
  __name: assert property (@(posedge __clk) disable iff (__disable) __prop);
`define EMO_ASSERT_NO_RESET(__name, __prop, __clk = clk_i) \
  __name: assert property (@(posedge __clk) __prop);
`define EMO_COVER(__name, __prop, __clk = clk_i) \
  __name: cover property (@(posedge __clk) __prop);

`endif

`endif
