// second_min: minimum over the valid lanes outside the band d1 +- excl
// (SPEC §4 m2), from the results of a first min_tree instead of a second
// full tree: the band lies inside the two aligned blocks of Block lanes
// around d1, so m2 = min(the first tree's block minima of every other
// block, the lanes of those two blocks outside the band) — a tree over
// Lanes/Block + 2*Block entries instead of Lanes.
//
// Parameters: Lanes (power of two, multiple of Block), ValWidth,
//             Block (power of two, >= 2*ExclMax), ExclMax, UserWidth,
//             LevelsPerStage (of the internal min_tree).
// Ports (all aligned, i.e. the first tree's outputs and its delayed inputs):
//             valid_i/val_i — the lanes (as given to the first tree);
//             d1_i — its argmin; excl_i — band half-width (<= ExclMax);
//             blk_valid_i/blk_min_i — its tap at level log2(Block);
//             user_i — side band.
//             valid_o — some valid lane lies outside the band; min_o = m2.
// Latency:    1 + ceil(clog2(Lanes/Block + 2*Block) / LevelsPerStage)
//             enabled cycles (128 lanes, Block 8, 1 level/stage: 6).
// No reset (pure datapath).
module second_min #(
  parameter int unsigned Lanes          = 128,
  parameter int unsigned ValWidth       = 7,
  parameter int unsigned Block          = 8,
  parameter int unsigned ExclMax        = 2,
  parameter int unsigned UserWidth      = 1,
  parameter int unsigned LevelsPerStage = 1,
  parameter int unsigned IdxWidth       = $clog2(Lanes),
  parameter int unsigned ExclWidth      = $clog2(ExclMax + 1)
) (
  input  logic                              clk_i,
  input  logic                              en_i,
  input  logic [Lanes-1:0]                  valid_i,
  input  logic [Lanes*ValWidth-1:0]         val_i,
  input  logic [IdxWidth-1:0]               d1_i,
  input  logic [ExclWidth-1:0]              excl_i,
  input  logic [Lanes/Block-1:0]            blk_valid_i,
  input  logic [(Lanes/Block)*ValWidth-1:0] blk_min_i,
  input  logic [UserWidth-1:0]              user_i,
  output logic                              valid_o,
  output logic [ValWidth-1:0]               min_o,
  output logic [UserWidth-1:0]              user_o
);
  localparam int unsigned NB     = Lanes / Block;
  localparam int unsigned BW     = $clog2(Block);
  localparam int unsigned Win    = 2 * Block;
  localparam int unsigned NTree  = NB + Win;

  // Lanes padded with one invalid block on each side: the window of two
  // blocks starting at padded block sel covers lanes (sel-1)*Block ...
  logic [Lanes+2*Block-1:0]          pvalid;
  logic [(Lanes+2*Block)*ValWidth-1:0] pval;
  assign pvalid = {{Block{1'b0}}, valid_i, {Block{1'b0}}};
  assign pval   = {{(Block*ValWidth){1'b0}}, val_i, {(Block*ValWidth){1'b0}}};

  // d1 = Block * hi + lo. The window covers the blocks hi-1, hi (lo in the
  // lower half) or hi, hi+1 (upper half); in padded blocks it starts at
  // sel = hi + upper. No adders: everything is an equality with a constant
  // or a function of (lo, excl), so the mask is one LUT level deep.
  localparam int unsigned HiW = IdxWidth - BW;
  logic [HiW-1:0] hi;
  logic [BW-1:0]  lo;
  logic           upper;
  assign hi    = d1_i[IdxWidth-1:BW];
  assign lo    = d1_i[BW-1:0];
  assign upper = d1_i[BW-1];
  logic [31:0] hi32;
  assign hi32 = 32'(hi);

  // Band mask of window lane k as a constant truth table over {excl, lo}:
  // lane k of the window is padded lane sel*Block + k, i.e. offset
  // k - Block + upper*Block - lo from d1.
  localparam int unsigned TT = 1 << (ExclWidth + BW);
  logic [Win-1:0] band;
  for (genvar k = 0; k < Win; k++) begin : g_band
    logic [TT-1:0] t;
    for (genvar e = 0; e < (1 << ExclWidth); e++) begin : g_e
      for (genvar l = 0; l < Block; l++) begin : g_l
        localparam integer B   = Block;
        localparam integer Off = k - B + ((l >= B / 2) ? B : 0) - l;
        assign t[e * Block + l] = (Off >= -e) && (Off <= e);
      end
    end
    assign band[k] = t[{excl_i, lo}];
  end

  logic [NTree-1:0]          tvalid_d, tvalid_q;
  logic [NTree*ValWidth-1:0] tval_d, tval_q;
  logic [UserWidth-1:0]      user_q;

  always_comb begin
    tvalid_d = '0;
    tval_d   = '0;
    // window lanes (padded block q = sel), masked by the band
    for (int q = 0; q <= NB; q++) begin
      if ((hi32 == 32'(q) && !upper) || (hi32 == 32'(q - 1) && upper)) begin
        for (int k = 0; k < Win; k++) begin
          tvalid_d[NB + k]                      = pvalid[q*Block + k] && !band[k];
          tval_d[(NB + k)*ValWidth +: ValWidth] = pval[(q*Block + k)*ValWidth +: ValWidth];
        end
      end
    end
    // block minima of the blocks outside the window (hi and hi -+ 1)
    for (int b = 0; b < NB; b++) begin
      tvalid_d[b] = blk_valid_i[b] && hi32 != 32'(b) && !(upper && hi32 == 32'(b - 1)) &&
                    !(!upper && hi32 == 32'(b + 1));
      tval_d[b*ValWidth +: ValWidth] = blk_min_i[b*ValWidth +: ValWidth];
    end
  end

  always_ff @(posedge clk_i) begin
    if (en_i) begin
      tvalid_q <= tvalid_d;
      tval_q   <= tval_d;
      user_q   <= user_i;
    end
  end

  logic [$clog2(NTree)-1:0] idx_unused;
  logic [(1 << $clog2(NTree))-1:0] tapv_unused;
  logic [(1 << $clog2(NTree))*ValWidth-1:0] tapm_unused;
  min_tree #(
    .Lanes(NTree), .ValWidth(ValWidth), .UserWidth(UserWidth),
    .LevelsPerStage(LevelsPerStage), .TapLevel(0)
  ) u_tree (
    .clk_i, .en_i, .valid_i(tvalid_q), .val_i(tval_q), .user_i(user_q),
    .valid_o, .min_o, .idx_o(idx_unused), .user_o,
    .tap_valid_o(tapv_unused), .tap_min_o(tapm_unused)
  );

`ifndef SYNTHESIS
  latency_check #(.Width(UserWidth), .Latency(elas_latency_pkg::second_min_latency(Lanes, Block, LevelsPerStage)))
    u_latency (.clk_i, .en_i, .in_i(user_i), .out_i(user_o));
`endif
endmodule
