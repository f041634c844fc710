// axis_skid_buffer: two-entry AXI-Stream register slice with a registered
// TREADY towards the source (s_ready_o comes straight from a flop), so a long
// combinational ready path never crosses it.
//
// Parameters: DataWidth — payload bits (pack TDATA, TLAST, TUSER, ... into it).
// Ports:      s_valid_i / s_ready_o / s_data_i  — upstream (slave) side,
//             m_valid_o / m_ready_i / m_data_o  — downstream (master) side.
// Latency:    1 cycle from an accepted input beat to m_valid_o; full
//             throughput (one beat per cycle) under any ready pattern.
// Reset:      rst_ni active-low synchronous; clears both entries.
`include "elas_assert.svh"

module axis_skid_buffer #(
  parameter int unsigned DataWidth = 32
) (
  input  logic                 clk_i,
  input  logic                 rst_ni,
  input  logic                 s_valid_i,
  output logic                 s_ready_o,
  input  logic [DataWidth-1:0] s_data_i,
  output logic                 m_valid_o,
  input  logic                 m_ready_i,
  output logic [DataWidth-1:0] m_data_o
);
  logic                 main_valid_q, skid_valid_q;
  logic [DataWidth-1:0] main_q, skid_q;
  logic                 main_load, skid_load;

  assign s_ready_o = !skid_valid_q;
  assign m_valid_o = main_valid_q;
  assign m_data_o  = main_q;

  // The main entry refills whenever it is empty or being consumed: from the
  // skid entry if that holds a beat, otherwise from the input.
  assign main_load = m_ready_i || !main_valid_q;
  assign skid_load = !main_load && s_valid_i && !skid_valid_q;

  always_ff @(posedge clk_i) begin
    if (!rst_ni) begin
      main_valid_q <= 1'b0;
      skid_valid_q <= 1'b0;
    end else if (main_load) begin
      main_valid_q <= skid_valid_q || s_valid_i;
      skid_valid_q <= 1'b0;
    end else if (skid_load) begin
      skid_valid_q <= 1'b1;
    end
  end

  always_ff @(posedge clk_i) begin
    if (main_load) main_q <= skid_valid_q ? skid_q : s_data_i;
    if (skid_load) skid_q <= s_data_i;
  end

  // AXI-Stream master rules on the output: TVALID held, payload stable.
  // (The tops check their stream inputs, where it is known when a source
  // may withdraw a beat.)
  `ELAS_ASSERT_AXIS(a_out, m_valid_o, m_ready_i, m_data_o)
  // A beat is never taken while both entries are full.
  `ELAS_ASSERT_NEVER(a_no_overflow, skid_valid_q && s_ready_o)
endmodule
