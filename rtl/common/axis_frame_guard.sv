// axis_frame_guard: one AXI-Stream input of a frame-based core with the
// bad-frame rules of SPEC §10, shared by the support pixel input, the dense
// pixel input and the dense grid stream. The consumer counts the frame's
// beats itself (it knows the frame's geometry); the guard turns the raw
// stream into "the frame's next beat", one per transfer (valid_o && ready_i):
//
//   exact frame  TLAST on the beat the consumer marks last_i: passed through;
//   short frame  TLAST before it: err_short_o pulses with that beat, and from
//                then on the guard supplies the missing beats as zeros
//                (valid_o = 1, data_o = 0) until the next start_i;
//   long frame   no TLAST on the last_i beat: err_long_o pulses with it, and
//                the stream's beats are dropped up to and including the
//                next TLAST, also across a following start_i (the next
//                frame's beats come after the drop).
//
// The upstream side takes beats only for a started frame: start_i opens the
// input for one transfer (up to and including one TLAST), so between frames
// no beat is taken except a long frame's tail being dropped, and a refused
// START (no start_i) takes nothing. The count of open transfers is 0, 1 or
// 2 (a long frame's tail still dropping when the next frame starts).
//
// Parameters: DataWidth; Skid — 1: the input goes through an
//             axis_skid_buffer (registered TREADY, one cycle latency), 0:
//             s_ready_o is combinational from ready_i and the guard's flops.
// Ports:      start_i — a frame starts (the consumer's go), the cycle before
//                       its first transfer at the earliest;
//             s_* — the raw stream (TLAST in s_last_i);
//             valid_o / ready_i / data_o — the frame's next beat; ready_i
//                       may be high without valid_o (nothing moves), and
//                       must be low once the consumer has its last beat;
//             last_i — the beat offered now is the frame's last (used on a
//                       transfer only);
//             err_short_o / err_long_o — one-cycle pulses on the transfer.
// Latency:    0 from the skid buffer's (or the raw stream's) head beat.
`include "elas_assert.svh"

module axis_frame_guard #(
  parameter int unsigned DataWidth = 32,
  parameter bit          Skid      = 1'b1
) (
  input  logic                 clk_i,
  input  logic                 rst_ni,
  input  logic                 start_i,
  input  logic                 s_valid_i,
  output logic                 s_ready_o,
  input  logic [DataWidth-1:0] s_data_i,
  input  logic                 s_last_i,
  output logic                 valid_o,
  input  logic                 ready_i,
  output logic [DataWidth-1:0] data_o,
  input  logic                 last_i,
  output logic                 err_short_o,
  output logic                 err_long_o
);
  logic                 open_q;        // transfers opened by start_i and not yet closed by a TLAST
  logic [1:0]           open_cnt_q;
  logic                 in_valid, in_ready, in_pop;
  logic                 h_valid, h_last;  // head beat (after the skid buffer)
  logic [DataWidth-1:0] h_data;
  logic                 short_q, drop_q;
  logic                 take, in_taken;

  // Upstream: only for an open transfer (start_i opens it in its own cycle,
  // a combination of flops in both cores).
  assign in_valid  = s_valid_i && (open_q || start_i);
  assign s_ready_o = in_ready && (open_q || start_i);
  assign in_taken  = s_valid_i && s_ready_o;

  if (Skid) begin : g_skid
    axis_skid_buffer #(.DataWidth(DataWidth + 1)) u_skid (
      .clk_i, .rst_ni,
      .s_valid_i(in_valid), .s_ready_o(in_ready), .s_data_i({s_last_i, s_data_i}),
      .m_valid_o(h_valid), .m_ready_i(in_pop), .m_data_o({h_last, h_data}));
  end else begin : g_direct
    assign in_ready = in_pop;
    assign h_valid  = in_valid;
    assign h_last   = s_last_i;
    assign h_data   = s_data_i;
  end

  // Head beat: dropped, or handed to the consumer; zeros after a short frame.
  assign in_pop      = drop_q || (ready_i && !short_q);
  assign valid_o     = short_q || (h_valid && !drop_q);
  assign data_o      = short_q ? '0 : h_data;
  assign take        = ready_i && h_valid && !drop_q && !short_q;   // a real beat of the frame
  assign err_short_o = take && h_last && !last_i;
  assign err_long_o  = take && last_i && !h_last;

  always_ff @(posedge clk_i) begin
    if (!rst_ni) begin
      open_cnt_q <= '0;
      short_q    <= 1'b0;
      drop_q     <= 1'b0;
    end else begin
      open_cnt_q <= open_cnt_q + 2'(start_i) - 2'(in_taken && s_last_i);
      if (start_i) short_q <= 1'b0;
      else if (err_short_o) short_q <= 1'b1;
      if (err_long_o) drop_q <= 1'b1;
      else if (drop_q && h_valid && h_last) drop_q <= 1'b0;
    end
  end
  assign open_q = open_cnt_q != 2'd0;

  `ELAS_ASSERT(a_open_range, open_cnt_q <= 2'd2)
  `ELAS_ASSERT_NEVER(a_open_not_wrapped, open_cnt_q == 2'd2 && start_i)
  // A short frame's TLAST closed the input.
  `ELAS_ASSERT(a_zero_when_short, short_q && !start_i |-> !h_valid)
endmodule
