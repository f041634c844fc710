// dense_subpixel: sub-pixel refinement of the winning disparity (SUBPIXEL_EN,
// docs/spec-decisions.md): the vertex of the parabola through the costs at
// d - 1, d, d + 1, in sixteenths, when both neighbours are candidates:
//   a = E(d-1) - E(d) >= 1,  b = E(d+1) - E(d) >= 0,
//   q = floor((33 a + b) / (2 (a + b)))   (= round-half-up(8 (a - b) / (a + b)) + 8, 0..16),
//   offset = min(q, 15) - 8,  value = 16 d + offset;
// otherwise (or with enable_i low) offset 0, value = 16 d.
//
// The cost vector is delayed by CostDelay steps to meet the argmin, then the
// two neighbours are selected by d (16:1 per block of 16 lanes, then across
// the blocks), and q comes from a five-step restoring division. No
// arithmetic on d: lane d of the "left" vector is lane d - 1 of the costs.
//
// Parameters: NumDisp (D); CostWidth; MaxCost — largest real cost (larger =
//             not a candidate); CostDelay — steps from cost_i to its argmin
//             (min_tree latency); UserWidth — side band.
// Timing:     cost_i of a pixel at step k, its argmin (min_i, idx_i, user_i)
//             at step k + CostDelay; value_o, idx_o, min_o, user_o Latency = 10
//             steps later (registers, value_o through one LUT level).
//             Registers named *_q[k] / stage k hold the pixel k steps after its
//             argmin. Blocks of 16 lanes: NumDisp <= 256.
// No reset (pure datapath).
module dense_subpixel #(
  parameter int unsigned NumDisp   = 128,
  parameter int unsigned CostWidth = 9,
  parameter int unsigned MaxCost   = 279,
  parameter int unsigned CostDelay = 7,
  parameter int unsigned UserWidth = 2,
  parameter int unsigned DispWidth = $clog2(NumDisp),
  parameter int unsigned ValWidth  = DispWidth + 4
) (
  input  logic                         clk_i,
  input  logic                         en_i,
  input  logic                         enable_i,     // SUBPIXEL_EN
  input  logic [NumDisp*CostWidth-1:0] cost_i,
  input  logic [CostWidth-1:0]         min_i,
  input  logic [DispWidth-1:0]         idx_i,
  input  logic [UserWidth-1:0]         user_i,
  output logic [ValWidth-1:0]          value_o,      // 16 d + offset
  output logic [CostWidth-1:0]         min_o,
  output logic [DispWidth-1:0]         idx_o,
  output logic [UserWidth-1:0]         user_o
);
  localparam int unsigned Latency = elas_latency_pkg::dense_subpixel_latency(NumDisp);
  localparam int unsigned Blocks  = (NumDisp + 15) / 16;
  localparam int unsigned XWidth  = CostWidth + 6;   // 33 a + b
  localparam int unsigned YWidth  = CostWidth + 2;   // 2 (a + b)
  localparam int unsigned Pad     = Blocks * 16;

  // ---- cost vector delayed to the argmin -----------------------------------
  logic [NumDisp*CostWidth-1:0] cost_q [0:CostDelay-1];
  always_ff @(posedge clk_i) begin
    if (en_i) begin
      cost_q[0] <= cost_i;
      for (int k = 1; k < CostDelay; k++) cost_q[k] <= cost_q[k-1];
    end
  end

  // Lane d of nb_l holds E(d-1), of nb_r E(d+1); outside 0..D-1 all ones
  // (above MaxCost: not a candidate). Padded to whole blocks.
  logic [Pad*CostWidth-1:0] nb_l, nb_r;
  always_comb begin
    nb_l = '1;
    nb_r = '1;
    for (int d = 1; d < NumDisp; d++) nb_l[d*CostWidth +: CostWidth] = cost_q[CostDelay-1][(d-1)*CostWidth +: CostWidth];
    for (int d = 0; d < NumDisp - 1; d++) nb_r[d*CostWidth +: CostWidth] = cost_q[CostDelay-1][(d+1)*CostWidth +: CostWidth];
  end

  // Side data through the stages: {min, idx, user}.
  localparam int unsigned SideWidth = CostWidth + DispWidth + UserWidth;
  logic [SideWidth-1:0] side_q [1:Latency];
  always_ff @(posedge clk_i) begin
    if (en_i) begin
      side_q[1] <= {min_i, idx_i, user_i};
      for (int k = 2; k <= Latency; k++) side_q[k] <= side_q[k-1];
    end
  end

  // Lane i of 16 CostWidth-bit lanes. An indexed part-select maps to about
  // 5.7 LUTs per bit of a 16:1 multiplexer; an AND-OR of a one-hot decode
  // took 9 (Yosys 0.23, measured).
  function automatic logic [CostWidth-1:0] pick(input logic [16*CostWidth-1:0] v, input logic [3:0] i);
    pick = v[32'(i)*CostWidth +: CostWidth];
  endfunction

  // ---- stage 1: 16:1 per block by d[3:0] -------------------------------------
  logic [Blocks*CostWidth-1:0] blk_l_q, blk_r_q;
  always_ff @(posedge clk_i) begin
    if (en_i) begin
      for (int b = 0; b < Blocks; b++) begin
        blk_l_q[b*CostWidth +: CostWidth] <= pick(nb_l[16*b*CostWidth +: 16*CostWidth], idx_i[3:0]);
        blk_r_q[b*CostWidth +: CostWidth] <= pick(nb_r[16*b*CostWidth +: 16*CostWidth], idx_i[3:0]);
      end
    end
  end

  // ---- stage 2: across the blocks by d[msb:4] ----------------------------------
  logic [CostWidth-1:0]    cl_q, cr_q;
  logic [DispWidth-1:0]    idx2;
  logic [3:0]              blk2;
  logic [16*CostWidth-1:0] blk_l_pad, blk_r_pad;
  assign idx2      = side_q[1][UserWidth +: DispWidth];
  assign blk2      = 4'(32'(idx2) >> 4);
  assign blk_l_pad = (16*CostWidth)'(blk_l_q);
  assign blk_r_pad = (16*CostWidth)'(blk_r_q);
  always_ff @(posedge clk_i) begin
    if (en_i) begin
      cl_q <= pick(blk_l_pad, blk2);
      cr_q <= pick(blk_r_pad, blk2);
    end
  end

  // ---- stage 3: a, b, whether both neighbours (and d) are candidates --------
  logic [CostWidth-1:0] c3, a_q, b_q;
  logic [DispWidth-1:0] idx3, idx_m1_q [3:Latency];   // visible at stage k
  logic                 ok_q [3:Latency];
  assign c3   = side_q[2][UserWidth + DispWidth +: CostWidth];
  assign idx3 = side_q[2][UserWidth +: DispWidth];
  always_ff @(posedge clk_i) begin
    if (en_i) begin
      a_q         <= cl_q - c3;
      b_q         <= cr_q - c3;
      ok_q[3]     <= enable_i && cl_q <= CostWidth'(MaxCost) && cr_q <= CostWidth'(MaxCost) &&
                     c3 <= CostWidth'(MaxCost);
      idx_m1_q[3] <= idx3 - 1'b1;
      for (int k = 4; k <= Latency; k++) begin
        ok_q[k]     <= ok_q[k-1];
        idx_m1_q[k] <= idx_m1_q[k-1];
      end
    end
  end

  // ---- stage 4: s = a + b; stage 5: X = 32 a + s, Y = 2 s ----------------------
  logic [CostWidth-1:0] a4_q;
  logic [CostWidth:0]   s_q;
  logic [XWidth-1:0]    x_q;
  logic [YWidth-1:0]    y_q;
  always_ff @(posedge clk_i) begin
    if (en_i) begin
      a4_q <= a_q;
      s_q  <= (CostWidth+1)'(a_q) + (CostWidth+1)'(b_q);
      x_q  <= XWidth'({a4_q, 5'b00000}) + XWidth'(s_q);
      y_q  <= YWidth'({s_q, 1'b0});
    end
  end

  // ---- stages 6..10: q = floor(X / Y), bits 4..0 --------------------------------
  // Step j tests bit 4 - j: R >= Y << (4 - j). q <= 16 (X <= 16.5 Y).
  logic [XWidth-1:0] r_q [0:4];
  logic [YWidth-1:0] yd_q [0:4];
  logic [4:0]        q_q [0:4];
  for (genvar j = 0; j < 5; j++) begin : g_div
    logic [XWidth:0]   diff;
    logic [XWidth-1:0] r_in;
    logic [YWidth-1:0] y_in;
    logic [4:0]        q_in;
    if (j == 0) begin : g_first
      assign r_in = x_q;
      assign y_in = y_q;
      assign q_in = '0;
    end else begin : g_next
      assign r_in = r_q[j-1];
      assign y_in = yd_q[j-1];
      assign q_in = q_q[j-1];
    end
    assign diff = {1'b0, r_in} - {1'b0, XWidth'(XWidth'(y_in) << (4 - j))};
    always_ff @(posedge clk_i) begin
      if (en_i) begin
        r_q[j]      <= diff[XWidth] ? r_in : diff[XWidth-1:0];
        q_q[j]      <= q_in | (diff[XWidth] ? 5'd0 : 5'(1 << (4 - j)));
        yd_q[j]     <= y_in;
      end
    end
  end
  logic [XWidth-1:0] r_unused;   // the remainder and divisor after the last step
  logic [YWidth-1:0] y_unused;
  assign r_unused = r_q[4];
  assign y_unused = yd_q[4];

  // offset = min(q, 15) - 8 as 4-bit two's complement u: q >= 8 -> {0, q[2:0]}
  // (16 d + u), q < 8 -> 16 (d - 1) + 8 + q = {d - 1, 1, q[2:0]}.
  logic [3:0]           q4;
  logic [DispWidth-1:0] idx_out;
  logic                 ok_out;
  assign q4      = q_q[4][4] ? 4'd15 : q_q[4][3:0];
  assign idx_out = side_q[Latency][UserWidth +: DispWidth];
  assign ok_out  = ok_q[Latency];
  assign value_o = !ok_out    ? ValWidth'({idx_out, 4'b0000}) :
                   q4[3]      ? ValWidth'({idx_out, 1'b0, q4[2:0]}) :
                                ValWidth'({idx_m1_q[Latency], 1'b1, q4[2:0]});
  assign {min_o, idx_o, user_o} = side_q[Latency];
endmodule
