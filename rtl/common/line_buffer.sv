// line_buffer: the last Rows image rows of a raster stream in ONE block RAM
// of (Rows*DataWidth)-bit words, read and written back shifted each pixel
// (TOOLCHAIN.md BRAM rules: one array, one write port, registered read,
// power-of-two Depth).
//
// Parameters: DataWidth — bits per pixel; Rows — rows kept (>= 1);
//             Depth — words, power of two >= the largest row width;
//             LateData — 0: the pixel written back is data_i of the cycle
//               that presented addr_i; 1: it is data_i of the NEXT enabled
//               cycle, so a recurrence can compute the pixel from col_o
//               (e.g. a filter whose output depends on the rows above).
// Ports:      en_i   — advance (one pixel per enabled cycle);
//             addr_i — column x of the pixel presented (data_i);
//             col_o  — registered, valid the enabled cycle after the pixel:
//                      (Rows+1) pixels of column x, element k at
//                      [k*DataWidth +: DataWidth] is row y-Rows+k, so element
//                      0 is the oldest row and element Rows is data_i itself
//                      (LateData = 0 only).
// Latency:    1 enabled cycle. Rows older than the frame's first row hold
//             stale data: the consumer masks them by row number.
// No reset (pure datapath).
module line_buffer #(
  parameter int unsigned DataWidth = 8,
  parameter int unsigned Rows      = 8,
  parameter int unsigned Depth     = 2048,
  parameter bit          LateData  = 1'b0,
  parameter int unsigned AddrWidth = $clog2(Depth)
) (
  input  logic                            clk_i,
  input  logic                            en_i,
  input  logic [AddrWidth-1:0]            addr_i,
  input  logic [DataWidth-1:0]            data_i,
  output logic [(Rows+1)*DataWidth-1:0]   col_o
);
  localparam int unsigned WordWidth = Rows * DataWidth;

  logic [WordWidth-1:0] mem [0:Depth-1];
  logic [WordWidth-1:0] rd_q;
  logic [AddrWidth-1:0] addr_q;
  logic [DataWidth-1:0] data_q;
  logic [WordWidth-1:0] wr_word;

  // Drop the oldest row, append the newest: the word read back for the next
  // row is again rows y+1-Rows .. y.
  logic [DataWidth-1:0] wr_pix;
  assign wr_pix = LateData ? data_i : data_q;
  if (Rows > 1) begin : g_shift
    assign wr_word = {wr_pix, rd_q[WordWidth-1:DataWidth]};
  end else begin : g_one
    assign wr_word = wr_pix;
  end

  always_ff @(posedge clk_i) begin
    if (en_i) begin
      mem[addr_q] <= wr_word;
      rd_q        <= mem[addr_i];
      addr_q      <= addr_i;
      data_q      <= data_i;
    end
  end

  assign col_o = {data_q, rd_q};
endmodule
