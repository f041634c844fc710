// support_matcher: F2 (SPEC §4) at one pixel per enabled cycle. Takes the
// census descriptors of the left and right pixel at the same centre
// position, keeps the last NumDisp right descriptors in a shift register,
// computes all Hamming costs (popcount_array: adder trees in DSP slices), the first
// minimum with its smallest index (min_tree), the minimum outside
// d1 +- M2_EXCL (second_min), the ratio / shift-sum test and the support
// left-right check (lr_check over the same costs; the left result waits for
// the finished right results in a delay_ram).
//
// Parameters: NumDisp (D lanes), Bits (descriptor bits), Rs (census radius),
//             InfoWidth (side band: position etc., carried with the pixel).
// Ports:      en_i — advance (all stages move together);
//             desc_l_i / desc_r_i — descriptors of centre x (raster order,
//               one position per enabled cycle, also outside the image; a
//               row is a run of positions, rows follow each other);
//             row_first_i — x <= Rs (resets the candidate count);
//             grow_i — x - Rs < DISP_NUM (one more candidate than at x - 1);
//             interior_i — pixel is interior: its candidates vote on the
//               right view; ok_i — interior and at least MIN_CANDIDATES
//               candidates; info_i — side band;
//             excl_i, ratio_i, lr_en_i, lr_thresh_i — registers (stable
//               during a frame).
//             s_valid_o / s_d_o — support disparity of that pixel, with
//             info_o, Latency enabled cycles after the inputs.
// Latency:    1 (shift register) + PcLat (popcount_array; 6 for 80 bits) +
//             D + 1 (the right results of x - d1 are final D steps after
//             x's costs) + 2 (lr_check verdict) = D + 10 for Ws = 9.
//             Without the check the result would come after 1 + PcLat +
//             Gap cycles (Gap: min_tree 2 levels per stage, second_min,
//             the test; 12 for D = 128).
// No reset: the side band's valid bits are flushed by the caller.
module support_matcher #(
  parameter int unsigned NumDisp   = 128,
  parameter int unsigned Bits      = 80,
  parameter int unsigned InfoWidth = 8,
  parameter int unsigned CostWidth = $clog2(Bits + 1),
  parameter int unsigned Lanes     = 1 << $clog2(NumDisp),
  parameter int unsigned IdxWidth  = $clog2(Lanes)
) (
  input  logic                 clk_i,
  input  logic                 en_i,
  input  logic [Bits-1:0]      desc_l_i,
  input  logic [Bits-1:0]      desc_r_i,
  input  logic                 row_first_i,
  input  logic                 grow_i,
  input  logic                 interior_i,
  input  logic                 ok_i,
  input  logic [InfoWidth-1:0] info_i,
  input  logic [1:0]           excl_i,
  input  logic [7:0]           ratio_i,
  input  logic                 lr_en_i,
  input  logic [7:0]           lr_thresh_i,
  output logic                 s_valid_o,
  output logic [7:0]           s_d_o,
  output logic [InfoWidth-1:0] info_o
);
  localparam int unsigned Block = 8;
  localparam int unsigned NB    = Lanes / Block;
  localparam int unsigned CW    = CostWidth;
  localparam int unsigned I1    = InfoWidth + 1;          // info + ok
  localparam int unsigned U0    = I1 + Lanes;             // + candidate mask
  localparam int unsigned U1    = U0 + Lanes * CW;        // + costs
  localparam int unsigned U2    = I1 + 1 + CW + IdxWidth; // info, ok, valid1, m1, d1
  // Latencies from the costs to the left result, for its delay to lr_check
  localparam int unsigned TreeLat = elas_latency_pkg::min_tree_latency(Lanes, 2);        // 2 levels per stage
  localparam int unsigned M2Lat   = elas_latency_pkg::second_min_latency(Lanes, Block, 1); // 1 level per stage
  localparam int unsigned Gap     = TreeLat + M2Lat + 2;                   // costs -> left result
  localparam int unsigned DW      = IdxWidth;                              // = lr_check's $clog2(NumDisp)
  localparam int unsigned DlDelay = NumDisp - Gap;                         // delay_ram offset
  localparam int unsigned DlDepth = 1 << $clog2(DlDelay + 1);

  // ---- stage 1: right descriptors of x - d, left descriptor, candidates
  logic [NumDisp*Bits-1:0] sr_q;  // lane d at [d*Bits +: Bits]: x - d
  logic [Bits-1:0]      cl_q;
  logic [Lanes-1:0]     cand_q;
  logic [I1-1:0]        info1_q;
  logic                 vote1_q;

  always_ff @(posedge clk_i) begin
    if (en_i) begin
      sr_q    <= {sr_q[(NumDisp-1)*Bits-1:0], desc_r_i};  // NumDisp >= 16
      cl_q    <= desc_l_i;
      // lane d is a candidate iff d <= min(DISP_NUM - 1, x - Rs)
      if (row_first_i)  cand_q <= Lanes'(1);
      else if (grow_i)  cand_q <= {cand_q[Lanes-2:0], 1'b1};
      info1_q <= {ok_i, info_i};
      vote1_q <= interior_i;
    end
  end

  // ---- stage 2..7: costs (level-A full adders in LUTs, adder tree in DSPs)
  logic [Lanes*CW-1:0]      cost;
  logic [U0-1:0]            t_pc;
  logic                     vote_pc;
  logic [NumDisp*CW-1:0]    cost_d;
  popcount_array #(.Lanes(NumDisp), .Width(Bits), .UserWidth(U0 + 1)) u_pc (
    .clk_i, .en_i, .a_i({NumDisp{cl_q}}), .b_i(sr_q), .user_i({vote1_q, cand_q, info1_q}), .count_o(cost_d),
    .user_o({vote_pc, t_pc}));
  assign cost = (Lanes*CW)'(cost_d);   // lanes NumDisp..Lanes-1: never candidates

  // The same costs for the right view: lane d of a non-interior pixel, or
  // beyond its dmax, is "none" (top bit set: above any real cost).
  logic [NumDisp*(CW+1)-1:0] lr_cost;
  always_comb begin
    for (int d = 0; d < NumDisp; d++)
      lr_cost[d*(CW+1) +: CW+1] = {!(vote_pc && t_pc[I1 + d]), cost_d[d*CW +: CW]};
  end

  // ---- stage 8..11: first minimum, block minima for m2
  logic [Lanes-1:0]  valid_l;
  logic [U1-1:0]     t_t1;
  logic              v1;
  logic [CW-1:0]     m1;
  logic [IdxWidth-1:0] d1;
  logic [NB-1:0]     blk_v;
  logic [NB*CW-1:0]  blk_m;
  assign valid_l = t_pc[I1 +: Lanes];

  min_tree #(.Lanes(Lanes), .ValWidth(CW), .UserWidth(U1), .LevelsPerStage(2),
             .TapLevel($clog2(Block))) u_tree (
    .clk_i, .en_i, .valid_i(valid_l), .val_i(cost), .user_i({cost, t_pc}),
    .valid_o(v1), .min_o(m1), .idx_o(d1), .user_o(t_t1),
    .tap_valid_o(blk_v), .tap_min_o(blk_m));

  // ---- stage 12..17: second minimum outside d1 +- excl
  logic          v2;
  logic [CW-1:0] m2;
  logic [U2-1:0] t_m2;
  second_min #(.Lanes(Lanes), .ValWidth(CW), .Block(Block), .ExclMax(2), .UserWidth(U2),
               .LevelsPerStage(1)) u_m2 (
    .clk_i, .en_i,
    .valid_i(t_t1[I1 +: Lanes]), .val_i(t_t1[U0 +: Lanes*CW]),
    .d1_i(d1), .excl_i(excl_i), .blk_valid_i(blk_v), .blk_min_i(blk_m),
    .user_i({d1, m1, v1, t_t1[I1-1:0]}),
    .valid_o(v2), .min_o(m2), .user_o(t_m2));

  // ---- stage 18: products; stage 19: the test
  logic [CW+7:0]     prod_q, lhs_q;
  logic [CW-1:0]     sum_q, m1_q;
  logic              zero_ratio_q, pre_ok_q;
  logic [IdxWidth-1:0] d1_q;
  logic [InfoWidth-1:0] info15_q;
  logic              s_valid_q;
  logic [IdxWidth-1:0] s_d_q;
  logic [InfoWidth-1:0] info16_q;

  always_ff @(posedge clk_i) begin
    if (en_i) begin
      prod_q       <= (CW+8)'(ratio_i) * (CW+8)'(m2);
      lhs_q        <= {t_m2[I1+1 +: CW], 8'b0};
      sum_q        <= (m2 >> 1) + (m2 >> 2) + (m2 >> 3) + (m2 >> 5);
      m1_q         <= t_m2[I1+1 +: CW];
      zero_ratio_q <= ratio_i == 8'd0;
      pre_ok_q     <= t_m2[I1-1] && t_m2[I1] && v2;   // ok, valid1, valid2
      d1_q         <= t_m2[I1+1+CW +: IdxWidth];
      info15_q     <= t_m2[InfoWidth-1:0];

      s_valid_q    <= pre_ok_q && (zero_ratio_q ? (m1_q < sum_q) : (lhs_q < prod_q));
      s_d_q        <= d1_q;
      info16_q     <= info15_q;
    end
  end

  // ---- support left-right check: the left result meets dRs(x - d1)
  logic [DW+InfoWidth:0] dl_r;   // {valid, d1, info}, D + 1 steps after the costs
  delay_ram #(.Width(1 + DW + InfoWidth), .Depth(DlDepth)) u_dl_delay (
    .clk_i, .en_i, .delay_i($clog2(DlDepth)'(DlDelay)),
    .data_i({s_valid_q, s_d_q, info16_q}), .data_o(dl_r));

  logic          lr_ok;
  logic [DW-1:0] lr_d;
  lr_check #(.NumDisp(NumDisp), .CostWidth(CW + 1), .MaxCost(Bits), .UserWidth(InfoWidth)) u_lr (
    .clk_i, .en_i, .lr_en_i, .lr_thresh_i, .cost_i(lr_cost),
    .dl_valid_i(dl_r[DW+InfoWidth]), .dl_i(dl_r[InfoWidth +: DW]), .user_i(dl_r[InfoWidth-1:0]),
    .ok_o(lr_ok), .disp_o(lr_d), .user_o(info_o));

`ifndef SYNTHESIS
  latency_check #(.Width(InfoWidth), .Latency(elas_latency_pkg::support_matcher_latency(NumDisp, Bits))) u_latency (
    .clk_i, .en_i, .in_i(info_i), .out_i(info_o));
`endif

  assign s_valid_o = lr_ok;
  assign s_d_o     = 8'(lr_d);
endmodule
