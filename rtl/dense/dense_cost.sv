// dense_cost: candidate set and penalised cost of every disparity lane
// (SPEC §9): candidate iff d <= dmax and (|d - mu| <= PLANE_RADIUS with a
// prior, or mask bit d); E = Hamming + PEN[|d - mu|] in the band, + PEN_OUT
// outside it; a non-candidate's cost is NoneBase + Hamming, in
// [NoneBase, 2^CostWidth) and so larger than any real cost (<= Bits + 255,
// the consumers' MaxCost): they test cost > MaxCost for "none".
//
// The penalty needs no per-lane table look-up: |d - mu| <= 7 is decided per
// lane, and inside that range d - mu is fixed by (d - mu) mod 16, so one
// shared 16-entry table rotated by mu[3:0] (entry c serves all lanes with
// d % 16 = c) gives both the band test and the penalty.
//
// Parameters: NumDisp (D); HamWidth — bits of a Hamming distance;
//             CostWidth — bits of a cost.
// Timing:     the pixel inputs (mu_*, dmax_i, interior_i) are presented one
//             enabled step before ham_i/mask_i; cost_o is registered one
//             step after ham_i. Lane d at [d*CostWidth +: CostWidth].
// No reset (pure datapath).
module dense_cost #(
  parameter int unsigned NumDisp   = 128,
  parameter int unsigned HamWidth  = 5,
  parameter int unsigned CostWidth = 9,
  parameter int unsigned DispWidth = $clog2(NumDisp),
  parameter int unsigned NoneBase  = (1 << CostWidth) - (1 << HamWidth)
) (
  input  logic                          clk_i,
  input  logic                          en_i,
  // step k
  input  logic [7:0]                    mu_i,
  input  logic                          mu_valid_i,
  input  logic [DispWidth-1:0]          dmax_i,
  input  logic                          interior_i,
  input  logic [2:0]                    plane_radius_i,
  input  logic [63:0]                   pen_i,       // PEN[i] at [8i +: 8]
  input  logic [7:0]                    pen_out_i,
  // step k + 1
  input  logic [NumDisp*HamWidth-1:0]   ham_i,
  input  logic [NumDisp-1:0]            mask_i,
  // step k + 2
  output logic [NumDisp*CostWidth-1:0]  cost_o
);
  // Lane d = 16 q + c. Range tests of d against per-pixel bounds split into
  // a shared part per block q and per column c, so each lane needs one
  // 6-input function: lo <= d iff q > lo_q, or q = lo_q and c >= lo_c.
  localparam int unsigned Blocks = (NumDisp + 15) / 16;

  logic [NumDisp-1:0] near_d, near_q;   // prior present and |d - mu| <= 7
  logic [NumDisp-1:0] le_d, le_q;       // interior and d <= dmax
  logic [15:0]        band_d, band_q;   // rotated: |off| <= PLANE_RADIUS
  logic [127:0]       pen_d, pen_q;     // rotated: penalty for d % 16 = c

  logic [3:0] off_m, off_a;
  logic signed [10:0] lo, hi;           // mu - 7, mu + 7
  logic [Blocks-1:0]  q_gt_lo, q_eq_lo, q_lt_hi, q_eq_hi, q_lt_dm, q_eq_dm;
  logic [15:0]        c_ge_lo, c_le_hi, c_le_dm;
  logic [7:0]         dmax8;

  assign lo    = $signed({3'b000, mu_i}) - 11'sd7;
  assign hi    = $signed({3'b000, mu_i}) + 11'sd7;
  assign dmax8 = 8'(dmax_i);

  always_comb begin
    off_m = '0;
    off_a = '0;
    for (int c = 0; c < 16; c++) begin
      off_m = 4'(c) - mu_i[3:0];                // (d - mu) mod 16
      off_a = off_m[3] ? 4'd0 - off_m : off_m;  // |d - mu| when |d - mu| <= 7
      band_d[c] = !off_a[3] && off_a[2:0] <= plane_radius_i;
      pen_d[8*c +: 8] = band_d[c] ? pen_i[8*off_a[2:0] +: 8] : pen_out_i;
      c_ge_lo[c] = 4'(c) >= lo[3:0];
      c_le_hi[c] = 4'(c) <= hi[3:0];
      c_le_dm[c] = 4'(c) <= dmax8[3:0];
    end
    for (int q = 0; q < Blocks; q++) begin
      q_gt_lo[q] = mu_valid_i && (lo < 0 || $signed(11'(q)) > (lo >>> 4));
      q_eq_lo[q] = mu_valid_i && lo >= 0 && $signed(11'(q)) == (lo >>> 4);
      q_lt_hi[q] = mu_valid_i && $signed(11'(q)) < (hi >>> 4);
      q_eq_hi[q] = mu_valid_i && $signed(11'(q)) == (hi >>> 4);
      q_lt_dm[q] = interior_i && 4'(q) < dmax8[7:4];
      q_eq_dm[q] = interior_i && 4'(q) == dmax8[7:4];
    end
    for (int d = 0; d < NumDisp; d++) begin
      near_d[d] = (q_gt_lo[d / 16] || (q_eq_lo[d / 16] && c_ge_lo[d % 16])) &&
                  (q_lt_hi[d / 16] || (q_eq_hi[d / 16] && c_le_hi[d % 16]));
      le_d[d]   = q_lt_dm[d / 16] || (q_eq_dm[d / 16] && c_le_dm[d % 16]);
    end
  end

  always_ff @(posedge clk_i) begin
    if (en_i) begin
      near_q <= near_d;
      le_q   <= le_d;
      band_q <= band_d;
      pen_q  <= pen_d;
    end
  end

  // Per lane only the addend is chosen in LUTs (one 6-input function per
  // bit: le, near, band, mask, PEN bit, PEN_OUT bit); the addition itself
  // runs in DSP SIMD fields. A non-candidate gets NoneBase + Hamming, which
  // stays inside CostWidth bits and above every real cost.
  logic [NumDisp*CostWidth-1:0] addend, ham_ext;
  for (genvar d = 0; d < NumDisp; d++) begin : g_lane
    logic       cand;
    logic [7:0] pen;
    assign cand = le_q[d] && ((near_q[d] && band_q[d % 16]) || mask_i[d]);
    assign pen  = near_q[d] ? pen_q[8*(d % 16) +: 8] : pen_out_i;
    assign addend[d*CostWidth +: CostWidth]  = cand ? CostWidth'(pen) : CostWidth'(NoneBase);
    assign ham_ext[d*CostWidth +: CostWidth] = CostWidth'(ham_i[d*HamWidth +: HamWidth]);
  end
  simd_add #(.Fields(NumDisp), .Width(CostWidth), .InReg(1'b0)) u_add (
    .clk_i, .en_i, .a_i(addend), .b_i(ham_ext), .sum_o(cost_o));
endmodule
