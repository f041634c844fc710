// stereo_census: the census front end of both cores (SPEC §3) — one
// line_buffer of {R, L} pixels (one block RAM for both views), a
// window_regs and a census per view. One raster position per en_i.
//
// Parameters: Window — odd census window (3..13); Depth — line buffer
//             words, a power of two >= the widest row.
// Ports:      en_i — advance; addr_i — column x of the pixels presented;
//             pix_l_i / pix_r_i — left / right pixel at (x, y);
//             desc_l_o / desc_r_o — descriptors (Window^2 - 1 bits, bit k
//               of the SPEC order at index k) of centre (x - r, y - r),
//               r = (Window - 1) / 2, for the position presented Latency
//               enabled cycles earlier.
// Latency:    3 enabled cycles (line buffer, window, census: 1 each).
//             Windows that reach above the frame's first row or across a
//             row end hold stale or neighbouring pixels: the consumer masks
//             such centres by position (only interior centres are exact).
// No reset (pure datapath).
module stereo_census #(
  parameter int unsigned Window    = 9,
  parameter int unsigned Depth     = 2048,
  parameter int unsigned AddrWidth = $clog2(Depth),
  parameter int unsigned Bits      = Window * Window - 1
) (
  input  logic                 clk_i,
  input  logic                 en_i,
  input  logic [AddrWidth-1:0] addr_i,
  input  logic [7:0]           pix_l_i,
  input  logic [7:0]           pix_r_i,
  output logic [Bits-1:0]      desc_l_o,
  output logic [Bits-1:0]      desc_r_o
);
  logic [Window*16-1:0]       col_lr;
  logic [Window*8-1:0]        col_l, col_r;
  logic [Window*Window*8-1:0] win_l, win_r;

  line_buffer #(.DataWidth(16), .Rows(Window - 1), .Depth(Depth)) u_lines (
    .clk_i, .en_i, .addr_i, .data_i({pix_r_i, pix_l_i}), .col_o(col_lr));
  always_comb begin
    for (int k = 0; k < Window; k++) begin
      col_l[k*8 +: 8] = col_lr[k*16 +: 8];
      col_r[k*8 +: 8] = col_lr[k*16 + 8 +: 8];
    end
  end
  window_regs #(.DataWidth(8), .Rows(Window), .Cols(Window)) u_win_l (
    .clk_i, .en_i, .col_i(col_l), .win_o(win_l));
  window_regs #(.DataWidth(8), .Rows(Window), .Cols(Window)) u_win_r (
    .clk_i, .en_i, .col_i(col_r), .win_o(win_r));
  census #(.Window(Window), .PixWidth(8)) u_census_l (.clk_i, .en_i, .win_i(win_l), .desc_o(desc_l_o));
  census #(.Window(Window), .PixWidth(8)) u_census_r (.clk_i, .en_i, .win_i(win_r), .desc_o(desc_r_o));
endmodule
