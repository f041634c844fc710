// record_packer: F4 (SPEC §6). Turns the kept map into 32-bit records
// [31:20] x, [19:8] y, [7:0] d, and ends the frame with the trailer
// 0xFFF00000 | min(count, 0xFFFFF), which carries TLAST.
//
// Ports:      start_i — clears the count (frame start);
//             en_i — a map position is consumed this cycle (the caller
//               only enables when ready_i is high, so a record is always
//               accepted); kept_i, x_i, y_i, d_i — that position;
//             last_i — it is the frame's last position: the trailer follows;
//             abort_i — end the frame now (trailer only, e.g. bad START);
//             ready_i — the output buffer accepts a beat this cycle;
//             valid_o / data_o / last_o — beat to the output buffer;
//             busy_o — the trailer is pending (the caller stops enabling);
//             done_o — one-cycle pulse: the trailer was accepted;
//             count_o — records of the current / last frame.
// Latency:    0 (records are combinational from the enabled position).
`include "elas_assert.svh"

module record_packer #(
  parameter int unsigned CountWidth = 24
) (
  input  logic                  clk_i,
  input  logic                  rst_ni,
  input  logic                  start_i,
  input  logic                  en_i,
  input  logic                  kept_i,
  input  logic [11:0]           x_i,
  input  logic [11:0]           y_i,
  input  logic [7:0]            d_i,
  input  logic                  last_i,
  input  logic                  abort_i,
  input  logic                  ready_i,
  output logic                  valid_o,
  output logic [31:0]           data_o,
  output logic                  last_o,
  output logic                  busy_o,
  output logic                  done_o,
  output logic [CountWidth-1:0] count_o
);
  logic                  pending_q;
  logic [CountWidth-1:0] count_q;
  logic                  rec, trl;

  assign rec     = en_i && kept_i;
  assign trl     = pending_q && ready_i;
  assign valid_o = rec || trl;
  assign data_o  = rec ? {x_i, y_i, d_i}
                       : {12'hFFF, (count_q > CountWidth'(20'hFFFFF)) ? 20'hFFFFF : 20'(count_q)};
  assign last_o  = !rec;
  assign busy_o  = pending_q;
  assign done_o  = trl;
  assign count_o = count_q;

  always_ff @(posedge clk_i) begin
    if (!rst_ni) begin
      pending_q <= 1'b0;
      count_q   <= '0;
    end else begin
      if (start_i) count_q <= '0;
      else if (rec && count_q != '1) count_q <= count_q + 1;
      if ((en_i && last_i) || abort_i) pending_q <= 1'b1;
      else if (trl) pending_q <= 1'b0;
    end
  end

  `ELAS_ASSERT_NEVER(a_one_beat, rec && pending_q)
  `ELAS_ASSERT(a_ready, rec |-> ready_i)
endmodule
