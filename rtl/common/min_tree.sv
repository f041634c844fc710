// min_tree: pipelined tournament tree over Lanes (value, valid) pairs.
// Returns the minimum over the valid lanes, its index (ties: the smallest
// index wins) and whether any lane was valid. A tap gives the per-block
// results of level TapLevel (blocks of 2^TapLevel lanes), delayed so that it
// is aligned with the final result.
//
// Parameters: Lanes (>= 2; padded to a power of two with invalid lanes),
//             ValWidth, UserWidth (side band carried with the same latency),
//             LevelsPerStage (tree levels between registers, >= 1),
//             TapLevel (0..clog2(Lanes)).
// Ports:      en_i — advance; valid_i[l], val_i[l*ValWidth +: ValWidth],
//             user_i — inputs (combinational into level 1);
//             valid_o, min_o, idx_o, user_o — registered result;
//             tap_valid_o[b], tap_min_o[b*ValWidth +: ValWidth] — minimum of
//             lanes b*2^TapLevel .. (b+1)*2^TapLevel-1, aligned with min_o.
//             min_o / tap_min_o are don't-care when the valid bit is 0.
// Latency:    ceil(clog2(Lanes) / LevelsPerStage) enabled cycles
//             (128 lanes, 1 level per stage: 7; 2 levels per stage: 4).
// No reset (pure datapath).
module min_tree #(
  parameter int unsigned Lanes          = 128,
  parameter int unsigned ValWidth       = 7,
  parameter int unsigned UserWidth      = 1,
  parameter int unsigned LevelsPerStage = 1,
  parameter int unsigned TapLevel       = 0,
  parameter int unsigned Levels         = $clog2(Lanes),
  parameter int unsigned IdxWidth       = Levels,
  parameter int unsigned TapBlocks      = (1 << Levels) >> TapLevel
) (
  input  logic                          clk_i,
  input  logic                          en_i,
  input  logic [Lanes-1:0]              valid_i,
  input  logic [Lanes*ValWidth-1:0]     val_i,
  input  logic [UserWidth-1:0]          user_i,
  output logic                          valid_o,
  output logic [ValWidth-1:0]           min_o,
  output logic [IdxWidth-1:0]           idx_o,
  output logic [UserWidth-1:0]          user_o,
  output logic [TapBlocks-1:0]          tap_valid_o,
  output logic [TapBlocks*ValWidth-1:0] tap_min_o
);
  localparam int unsigned P = 1 << Levels;
  // One register every LevelsPerStage levels and after the last.
  localparam int unsigned Latency = (Levels + LevelsPerStage - 1) / LevelsPerStage;
  if (Levels == $clog2(Lanes) && Latency != elas_latency_pkg::min_tree_latency(Lanes, LevelsPerStage))
  begin : g_bad_latency
    $error("min_tree: elas_latency_pkg::min_tree_latency does not match the register levels");
  end
  localparam int unsigned TapBits = TapBlocks * (ValWidth + 1);

  // Level 0: the padded lanes. A node's record is {valid, value}; the index
  // is kept separately (IdxWidth bits, upper bits zero below the top).
  logic [P-1:0]          valid0;
  logic [P*ValWidth-1:0] val0;
  logic [TapBits-1:0]    tap0;
  assign valid0 = P'(valid_i);
  assign val0   = (P*ValWidth)'(val_i);
  always_comb begin
    for (int b = 0; b < TapBlocks; b++) tap0[b*(ValWidth+1) +: ValWidth+1] = '0;
    if (TapLevel == 0)
      for (int b = 0; b < TapBlocks; b++)
        tap0[b*(ValWidth+1) +: ValWidth+1] = {valid0[b], val0[b*ValWidth +: ValWidth]};
  end

  for (genvar l = 1; l <= Levels; l++) begin : g_lvl
    localparam int unsigned NIn  = P >> (l - 1);
    localparam int unsigned NOut = P >> l;
    localparam bit          Reg  = (l % LevelsPerStage == 0) || (l == Levels);
    logic [NIn-1:0]           vin;
    logic [NIn*ValWidth-1:0]  xin;
    logic [NIn*IdxWidth-1:0]  iin;
    logic [UserWidth-1:0]     uin;
    logic [TapBits-1:0]       tin;
    logic [NOut-1:0]          vd, v;
    logic [NOut*ValWidth-1:0] xd, x;
    logic [NOut*IdxWidth-1:0] id, i;
    logic [UserWidth-1:0]     u;
    logic [TapBits-1:0]       td, t;
    if (l == 1) begin : g_first
      assign vin = valid0;
      assign xin = val0;
      assign iin = '0;
      assign uin = user_i;
      assign tin = tap0;
    end else begin : g_next
      assign vin = g_lvl[l-1].v;
      assign xin = g_lvl[l-1].x;
      assign iin = g_lvl[l-1].i;
      assign uin = g_lvl[l-1].u;
      assign tin = g_lvl[l-1].t;
    end
    always_comb begin
      for (int n = 0; n < NOut; n++) begin
        logic take_right;
        take_right = vin[2*n+1] &&
                     (!vin[2*n] || (xin[(2*n+1)*ValWidth +: ValWidth] < xin[2*n*ValWidth +: ValWidth]));
        vd[n] = vin[2*n] || vin[2*n+1];
        xd[n*ValWidth +: ValWidth] = take_right ? xin[(2*n+1)*ValWidth +: ValWidth]
                                                : xin[2*n*ValWidth +: ValWidth];
        id[n*IdxWidth +: IdxWidth] = take_right ? (iin[(2*n+1)*IdxWidth +: IdxWidth] | IdxWidth'(1 << (l - 1)))
                                                : iin[2*n*IdxWidth +: IdxWidth];
      end
    end
    if (l == TapLevel) begin : g_tap
      logic [TapBits-1:0] tin_unused;  // the tap starts here
      assign tin_unused = tin;
      always_comb begin
        for (int b = 0; b < NOut; b++) td[b*(ValWidth+1) +: ValWidth+1] = {vd[b], xd[b*ValWidth +: ValWidth]};
      end
    end else begin : g_tap_pass
      assign td = tin;
    end
    if (Reg) begin : g_reg
      logic [NOut-1:0]          v_q;
      logic [NOut*ValWidth-1:0] x_q;
      logic [NOut*IdxWidth-1:0] i_q;
      logic [UserWidth-1:0]     u_q;
      logic [TapBits-1:0]       t_q;
      always_ff @(posedge clk_i) begin
        if (en_i) begin
          v_q <= vd;
          x_q <= xd;
          i_q <= id;
          u_q <= uin;
          t_q <= td;
        end
      end
      assign v = v_q;
      assign x = x_q;
      assign i = i_q;
      assign u = u_q;
      assign t = t_q;
    end else begin : g_comb
      assign v = vd;
      assign x = xd;
      assign i = id;
      assign u = uin;
      assign t = td;
    end
  end

  assign valid_o = g_lvl[Levels].v[0];
  assign min_o   = g_lvl[Levels].x;
  assign idx_o   = g_lvl[Levels].i;
  assign user_o  = g_lvl[Levels].u;
`ifndef SYNTHESIS
  if (Latency > 0) begin : g_latency_check
    latency_check #(.Width(UserWidth), .Latency(Latency)) u_latency (.clk_i, .en_i, .in_i(user_i), .out_i(user_o));
  end
`endif
  always_comb begin
    for (int b = 0; b < TapBlocks; b++) begin
      tap_valid_o[b]                   = g_lvl[Levels].t[b*(ValWidth+1) + ValWidth];
      tap_min_o[b*ValWidth +: ValWidth] = g_lvl[Levels].t[b*(ValWidth+1) +: ValWidth];
    end
  end
endmodule
