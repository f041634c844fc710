// Test wrapper: consistency_window -> redundancy_check, the F3 half of
// elas_support, fed with a support map in raster order.
module tb_support_filter #(
  parameter int unsigned Q        = 4,
  parameter int unsigned RDistMax = 8,
  parameter int unsigned MaxWidth = 64
) (
  input  logic        clk_i,
  input  logic        en_i,
  input  logic        s_valid_i,
  input  logic [7:0]  s_d_i,
  input  logic [11:0] x_i,
  input  logic [12:0] y_i,
  input  logic [11:0] w_i,
  input  logic [11:0] h_i,
  input  logic [7:0]  incon_thresh_i,
  input  logic [7:0]  min_support_i,
  input  logic [3:0]  redun_dist_i,
  input  logic [7:0]  redun_thresh_i,
  output logic        c_valid_o,
  output logic [7:0]  c_d_o,
  output logic [11:0] c_x_o,
  output logic [12:0] c_y_o,
  output logic        k_valid_o,
  output logic [7:0]  k_d_o,
  output logic [11:0] k_x_o,
  output logic [12:0] k_y_o
);
  logic c_info, k_info_unused;
  consistency_window #(.Q(Q), .MaxWidth(MaxWidth), .YOff(32), .InfoWidth(1)) u_cons (
    .clk_i, .en_i, .s_valid_i, .s_d_i, .x_i, .y_i, .info_i(1'b0), .w_i, .h_i,
    .thresh_i(incon_thresh_i), .min_support_i, .c_valid_o, .c_d_o, .x_o(c_x_o), .y_o(c_y_o),
    .info_o(c_info));
  redundancy_check #(.RedunDistMax(RDistMax), .MaxWidth(MaxWidth), .YOff(32), .InfoWidth(1)) u_redun (
    .clk_i, .en_i, .c_valid_i(c_valid_o), .c_d_i(c_d_o), .x_i(c_x_o), .y_i(c_y_o), .info_i(c_info),
    .dist_i(redun_dist_i), .thresh_i(redun_thresh_i), .k_valid_o, .k_d_o, .x_o(k_x_o), .y_o(k_y_o),
    .info_o(k_info_unused));
endmodule
