// lr_check: the one-pass left-right check over the costs of a left matcher,
// without a second Hamming array: the dense stage's (SPEC §9, over E(x, d))
// and the support stage's (SPEC §4, over the support costs C(x, d)).
//
// A shift array of NumDisp (cost, d) accumulators: after the costs of left
// pixel x, slot j holds the best (smallest cost, ties to the smallest d) of
// cost(x', x' - xr) over x' = xr .. x for right pixel xr = x - j; slot 0 restarts
// with cost(x, 0), slot j takes slot j-1 and cost(x, j). Slot D-1 is then final:
// dR(x - D + 1). Pixels continue across rows and frames as one stream, which
// is safe because a lane that would mix rows (d > x - r) is never a
// candidate, so its cost is above MaxCost ("none"). The finished dR values go
// into a ring (2D entries, block/LUT RAM); the left result arrives D+1 steps
// after its costs (delayed by the caller) and reads dR(x - dL) from the ring.
//
// Parameters: NumDisp (D); CostWidth; UserWidth — side band carried with the
//             left result; MaxCost — largest real cost (larger = none).
// Timing:     cost_i at step k (lane d at [d*CostWidth +: CostWidth], above
//             MaxCost = not a candidate); the left result of the pixel whose costs
//             came at step k must be presented at step k + D + 1; its
//             verdict comes two steps later (ok_o, disp_o, user_o).
// No reset (pure datapath: stale entries only ever meet non-candidates).
module lr_check #(
  parameter int unsigned NumDisp   = 128,
  parameter int unsigned CostWidth = 9,
  parameter int unsigned MaxCost   = 279,
  parameter int unsigned UserWidth = 1,
  parameter int unsigned DispWidth = $clog2(NumDisp)
) (
  input  logic                          clk_i,
  input  logic                          en_i,
  input  logic                          lr_en_i,
  input  logic [7:0]                    lr_thresh_i,
  input  logic [NumDisp*CostWidth-1:0]  cost_i,
  input  logic                          dl_valid_i,
  input  logic [DispWidth-1:0]          dl_i,
  input  logic [UserWidth-1:0]          user_i,
  output logic                          ok_o,       // dL valid and passes the check
  output logic [DispWidth-1:0]          disp_o,     // dL
  output logic [UserWidth-1:0]          user_o
);
  localparam int unsigned RingAddr = $clog2(2 * NumDisp);

  logic [NumDisp*CostWidth-1:0] acc_cost_q;
  logic [NumDisp*DispWidth-1:0] acc_d_q;

  // Slot 0 starts a new right pixel; slot j keeps the older (smaller d)
  // entry on a tie.
  always_ff @(posedge clk_i) begin
    if (en_i) begin
      acc_cost_q[0 +: CostWidth] <= cost_i[0 +: CostWidth];
      acc_d_q[0 +: DispWidth]    <= '0;
      for (int j = 1; j < NumDisp; j++) begin
        if (cost_i[j*CostWidth +: CostWidth] < acc_cost_q[(j-1)*CostWidth +: CostWidth]) begin
          acc_cost_q[j*CostWidth +: CostWidth] <= cost_i[j*CostWidth +: CostWidth];
          acc_d_q[j*DispWidth +: DispWidth]    <= DispWidth'(j);
        end else begin
          acc_cost_q[j*CostWidth +: CostWidth] <= acc_cost_q[(j-1)*CostWidth +: CostWidth];
          acc_d_q[j*DispWidth +: DispWidth]    <= acc_d_q[(j-1)*DispWidth +: DispWidth];
        end
      end
    end
  end

  // Finished right results: {present, dR}.
  logic [DispWidth:0]  ring [0:(1 << RingAddr)-1];
  logic [RingAddr-1:0] wr_q;   // free running: only differences matter
  logic [DispWidth:0]  dr_q;
  logic                dl_valid_q;
  logic [DispWidth-1:0] dl_q;
  logic [UserWidth-1:0] user_q;
  logic                 last_slot_present;
  logic [DispWidth:0]   thresh_c;   // LR_THRESH clamped to D (larger never differs)
  assign thresh_c = 9'(lr_thresh_i) > 9'(NumDisp) ? (DispWidth+1)'(NumDisp) : (DispWidth+1)'(lr_thresh_i);

  assign last_slot_present = acc_cost_q[(NumDisp-1)*CostWidth +: CostWidth] <= CostWidth'(MaxCost);

  always_ff @(posedge clk_i) begin
    if (en_i) begin
      ring[wr_q] <= {last_slot_present, acc_d_q[(NumDisp-1)*DispWidth +: DispWidth]};
      dr_q       <= ring[wr_q - RingAddr'(1) - RingAddr'(dl_i)];
      wr_q       <= wr_q + 1'b1;
      dl_valid_q <= dl_valid_i;
      dl_q       <= dl_i;
      user_q     <= user_i;
    end
  end

  // Verdict, registered: |dR - dL| <= LR_THRESH as dL - T <= dR <= dL + T.
  logic signed [DispWidth+1:0] dr_s, lo_s, hi_s;
  logic                        ok_q;
  logic [DispWidth-1:0]        disp_q;
  logic [UserWidth-1:0]        user_o_q;
  assign dr_s = $signed({2'b00, dr_q[DispWidth-1:0]});
  assign lo_s = $signed({2'b00, dl_q}) - $signed({1'b0, thresh_c});
  assign hi_s = $signed({2'b00, dl_q}) + $signed({1'b0, thresh_c});

  always_ff @(posedge clk_i) begin
    if (en_i) begin
      ok_q     <= dl_valid_q && (!lr_en_i || (dr_q[DispWidth] && dr_s >= lo_s && dr_s <= hi_s));
      disp_q   <= dl_q;
      user_o_q <= user_q;
    end
  end
  assign ok_o   = ok_q;
  assign disp_o = disp_q;
  assign user_o = user_o_q;

`ifndef SYNTHESIS
  latency_check #(.Width(UserWidth), .Latency(elas_latency_pkg::lr_check_latency(NumDisp))) u_latency (
    .clk_i, .en_i, .in_i(user_i), .out_i(user_o));
`endif
endmodule
