// window_regs: sliding Rows x Cols window of a raster stream, fed one column
// per enabled cycle (e.g. line_buffer's col_o).
//
// Parameters: DataWidth — bits per pixel; Rows, Cols — window size.
// Ports:      col_i — Rows pixels of the new column, element i at
//                     [i*DataWidth +: DataWidth] (row i of the window);
//             win_o — registered window, row-major: pixel (row i, column j)
//                     at [(i*Cols + j)*DataWidth +: DataWidth]; column
//                     Cols-1 is the newest column, column 0 the oldest.
// Latency:    1 enabled cycle (col_i appears as column Cols-1).
// No reset (pure datapath); the consumer masks columns that wrap a row end.
module window_regs #(
  parameter int unsigned DataWidth = 8,
  parameter int unsigned Rows      = 9,
  parameter int unsigned Cols      = 9
) (
  input  logic                              clk_i,
  input  logic                              en_i,
  input  logic [Rows*DataWidth-1:0]         col_i,
  output logic [Rows*Cols*DataWidth-1:0]    win_o
);
  logic [Rows*DataWidth-1:0] cols_q [0:Cols-1];

  always_ff @(posedge clk_i) begin
    if (en_i) begin
      for (int j = 0; j < Cols - 1; j++) cols_q[j] <= cols_q[j+1];
      cols_q[Cols-1] <= col_i;
    end
  end

  always_comb begin
    for (int i = 0; i < Rows; i++)
      for (int j = 0; j < Cols; j++)
        win_o[(i*Cols + j)*DataWidth +: DataWidth] = cols_q[j][i*DataWidth +: DataWidth];
  end
endmodule
