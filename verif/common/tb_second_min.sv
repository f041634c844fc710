// Test wrapper: min_tree (with its level-3 tap) -> second_min, the way the
// support core finds m1, d1 and m2. Costs and valid bits reach second_min
// through the first tree's side band, so everything stays aligned.
module tb_second_min #(
  parameter int unsigned Lanes    = 128,
  parameter int unsigned ValWidth = 7,
  parameter int unsigned Block    = 8
) (
  input  logic                       clk_i,
  input  logic                       en_i,
  input  logic [Lanes-1:0]           valid_i,
  input  logic [Lanes*ValWidth-1:0]  val_i,
  input  logic [1:0]                 excl_i,
  input  logic [15:0]                tag_i,
  output logic                       valid1_o,
  output logic [ValWidth-1:0]        m1_o,
  output logic [$clog2(Lanes)-1:0]   d1_o,
  output logic                       valid2_o,
  output logic [ValWidth-1:0]        m2_o,
  output logic [15:0]                tag_o
);
  localparam int unsigned NB = Lanes / Block;
  localparam int unsigned UW = Lanes + Lanes * ValWidth + 2 + 16;

  logic [UW-1:0]           u1;
  logic [NB-1:0]           tv;
  logic [NB*ValWidth-1:0]  tm;
  logic [$clog2(Lanes)-1:0] d1;
  logic [ValWidth-1:0]     m1;
  logic                    v1;
  logic [1+ValWidth+$clog2(Lanes)+16-1:0] u2;

  min_tree #(.Lanes(Lanes), .ValWidth(ValWidth), .UserWidth(UW), .LevelsPerStage(2),
             .TapLevel($clog2(Block))) u_t1 (
    .clk_i, .en_i, .valid_i, .val_i, .user_i({tag_i, excl_i, valid_i, val_i}),
    .valid_o(v1), .min_o(m1), .idx_o(d1), .user_o(u1), .tap_valid_o(tv), .tap_min_o(tm));

  second_min #(.Lanes(Lanes), .ValWidth(ValWidth), .Block(Block), .ExclMax(2),
               .UserWidth(1 + ValWidth + $clog2(Lanes) + 16)) u_m2 (
    .clk_i, .en_i,
    .valid_i(u1[Lanes*ValWidth +: Lanes]), .val_i(u1[0 +: Lanes*ValWidth]),
    .d1_i(d1), .excl_i(u1[Lanes*ValWidth+Lanes +: 2]),
    .blk_valid_i(tv), .blk_min_i(tm),
    .user_i({u1[UW-1 -: 16], v1, m1, d1}),
    .valid_o(valid2_o), .min_o(m2_o), .user_o(u2));

  assign {tag_o, valid1_o, m1_o, d1_o} = u2;
endmodule
