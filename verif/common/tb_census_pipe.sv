// Test wrapper: line_buffer -> window_regs -> census, the census front end
// of both cores. One pixel per en_i; desc_o belongs to the pixel presented
// 3 enabled cycles earlier, centre (x - r, y - r).
module tb_census_pipe #(
  parameter int unsigned Window = 9,
  parameter int unsigned Depth  = 64
) (
  input  logic                         clk_i,
  input  logic                         en_i,
  input  logic [$clog2(Depth)-1:0]     x_i,
  input  logic [7:0]                   pix_i,
  output logic [Window*Window-2:0]     desc_o
);
  logic [Window*8-1:0]        col;
  logic [Window*Window*8-1:0] win;

  line_buffer #(.DataWidth(8), .Rows(Window - 1), .Depth(Depth)) u_lb (
    .clk_i, .en_i, .addr_i(x_i), .data_i(pix_i), .col_o(col));
  window_regs #(.DataWidth(8), .Rows(Window), .Cols(Window)) u_win (
    .clk_i, .en_i, .col_i(col), .win_o(win));
  census #(.Window(Window), .PixWidth(8)) u_census (
    .clk_i, .en_i, .win_i(win), .desc_o);
endmodule
