// elas_assert.svh: assertion macros of every RTL file (after lowRISC's
// prim_assert). Concurrent properties are sampled at the rising clock edge
// and disabled while the active-low reset is low; under SYNTHESIS (Yosys,
// Vivado) every macro expands to nothing. A failing assertion names itself
// and its instance and stops the simulation (Verilator --assert).
//
//   `ELAS_ASSERT(name, prop [, clk = clk_i, rst_n = rst_ni])
//       prop holds in every cycle out of reset (|-> and |=> allowed).
//   `ELAS_ASSERT_NEVER(name, prop [, clk, rst_n])
//       prop never holds out of reset.
//   `ELAS_ASSERT_INIT(name, prop)
//       prop holds at time 0 (parameter relations that elaborate but are
//       illegal at run time; elaboration-time limits use a generate-scope
//       $error instead, which stops Yosys too).
//   `ELAS_ASSERT_AXIS(name, valid, ready, payload [, clk, rst_n])
//       AXI4-Stream rule of one stream, for inputs and outputs alike: once
//       TVALID is up without TREADY, TVALID stays up and the payload
//       (TDATA, TLAST, ...) stays stable until the handshake. Gives
//       name_valid_held and name_payload_stable.
//
// The include directory is rtl/common; every reader passes it (Verilator
// -I, Yosys read_verilog -I, Vivado include_dirs).
`ifndef ELAS_ASSERT_SVH
`define ELAS_ASSERT_SVH

`ifndef SYNTHESIS

`define ELAS_ASSERT(name, prop, clk = clk_i, rst_n = rst_ni) \
  name : assert property (@(posedge clk) disable iff (!(rst_n)) (prop)) \
    else $error("assertion %s failed in %m", `"name`");

`define ELAS_ASSERT_NEVER(name, prop, clk = clk_i, rst_n = rst_ni) \
  `ELAS_ASSERT(name, !(prop), clk, rst_n)

`define ELAS_ASSERT_INIT(name, prop) \
  initial begin : name \
    assert (prop) else $fatal(1, "initial check %s failed in %m", `"name`"); \
  end

`define ELAS_ASSERT_AXIS(name, valid, ready, payload, clk = clk_i, rst_n = rst_ni) \
  `ELAS_ASSERT(name``_valid_held, (valid) && !(ready) |=> (valid), clk, rst_n) \
  `ELAS_ASSERT(name``_payload_stable, (valid) && !(ready) |=> $stable(payload), clk, rst_n)

`else

`define ELAS_ASSERT(name, prop, clk = clk_i, rst_n = rst_ni)
`define ELAS_ASSERT_NEVER(name, prop, clk = clk_i, rst_n = rst_ni)
`define ELAS_ASSERT_INIT(name, prop)
`define ELAS_ASSERT_AXIS(name, valid, ready, payload, clk = clk_i, rst_n = rst_ni)

`endif
`endif
