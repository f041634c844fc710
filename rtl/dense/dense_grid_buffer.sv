// dense_grid_buffer: receives s_axis_grid (SPEC §7: ceil(D/64) 64-bit beats
// per cell, least significant first, cells in raster order, TLAST on the
// frame's last beat) into a ping-pong block RAM holding two cell rows: the
// row the matcher reads and the next one. Cell row r goes to bank r % 2 and
// may only be written once the reader has moved past row r-2, so the stream
// is back-pressured until a bank is free; the matcher in turn waits until
// rows_loaded_o covers the row it needs.
//
// Bad frames (SPEC §10) are axis_frame_guard's (no skid buffer: TREADY is
// combinational from the bank state): TLAST before the frame's last beat
// sets err_short_o and the missing beats are generated as zeros (one per
// cycle); no TLAST on the last beat sets err_long_o and the stream's beats
// are dropped up to and including the next TLAST (also across a following
// start_i).
//
// Parameters: NumDisp (D); MaxGridCols — cells per row the buffer holds.
// Ports:      start_i — frame start (width_i/height_i/grid_size_i must be
//                       valid and stay stable until the next start);
//             read_row_i — cell row the reader uses (rows below it are free);
//             rows_loaded_o — cell rows completely written this frame;
//             rd_en_i/rd_bank_i/rd_col_i — read of one cell, mask_o
//                       registered (valid the enabled cycle after).
`include "elas_assert.svh"

module dense_grid_buffer #(
  parameter int unsigned NumDisp     = 128,
  parameter int unsigned MaxGridCols = 512,
  parameter int unsigned DimWidth    = 13,
  parameter int unsigned ColWidth    = $clog2(MaxGridCols),
  parameter int unsigned RowWidth    = 12
) (
  input  logic                clk_i,
  input  logic                rst_ni,
  input  logic                start_i,
  input  logic [DimWidth-1:0] width_i,
  input  logic [DimWidth-1:0] height_i,
  input  logic [6:0]          grid_size_i,
  input  logic                s_axis_grid_tvalid,
  output logic                s_axis_grid_tready,
  input  logic [63:0]         s_axis_grid_tdata,
  input  logic                s_axis_grid_tlast,
  input  logic [RowWidth-1:0] read_row_i,
  output logic [RowWidth-1:0] rows_loaded_o,
  input  logic                rd_en_i,
  input  logic                rd_bank_i,
  input  logic [ColWidth-1:0] rd_col_i,
  output logic [NumDisp-1:0]  mask_o,
  output logic                err_short_o,
  output logic                err_long_o
);
  localparam int unsigned Words     = (NumDisp + 63) / 64;
  localparam int unsigned MaskWidth = 64 * Words;
  localparam int unsigned AddrWidth = ColWidth + 1;

  logic [NumDisp-1:0] mem [0:(1 << AddrWidth)-1];
  logic [NumDisp-1:0] rd_q;

  logic                active_q;
  logic [$clog2(Words+1)-1:0] word_q;
  logic [ColWidth-1:0] col_q;
  logic [DimWidth-1:0] cols_left_q, rows_left_q;  // pixels from this cell to the row/column end
  logic [RowWidth-1:0] row_q, limit_q;             // limit: the reader's row + 2

  logic room, take, last_word, last_col, last_row, last_beat;
  logic g_valid, g_ready;
  logic [63:0] beat;   // zeros after a short frame
  logic [MaskWidth-1:0] cell_word;

  // Row r may be written once the reader is at row r-1 or later. limit_q
  // follows read_row_i one cycle late (it only grows, so late is safe) and
  // row_q never passes it, so the test is an equality.
  assign room      = row_q != limit_q;
  assign g_ready   = active_q && room;
  assign take      = g_ready && g_valid;
  assign last_word = word_q == ($clog2(Words+1))'(Words - 1);
  assign last_col  = cols_left_q <= DimWidth'(grid_size_i);
  assign last_row  = rows_left_q <= DimWidth'(grid_size_i);
  assign last_beat = last_word && last_col && last_row;

  axis_frame_guard #(.DataWidth(64), .Skid(1'b0)) u_guard (
    .clk_i, .rst_ni, .start_i,
    .s_valid_i(s_axis_grid_tvalid), .s_ready_o(s_axis_grid_tready), .s_data_i(s_axis_grid_tdata),
    .s_last_i(s_axis_grid_tlast),
    .valid_o(g_valid), .ready_i(g_ready), .data_o(beat), .last_i(last_beat),
    .err_short_o, .err_long_o);

  assign rows_loaded_o = row_q;

  if (Words > 1) begin : g_stage
    logic [64*(Words-1)-1:0] stage_q;
    always_ff @(posedge clk_i) begin
      for (int k = 0; k < Words - 1; k++)
        if (take && word_q == ($clog2(Words+1))'(k)) stage_q[64*k +: 64] <= beat;
    end
    assign cell_word = {beat, stage_q};
  end else begin : g_single
    assign cell_word = beat;
  end
  if (MaskWidth > NumDisp) begin : g_pad
    logic [MaskWidth-NumDisp-1:0] pad_unused;  // bits of the last beat above D
    assign pad_unused = cell_word[MaskWidth-1:NumDisp];
  end

  always_ff @(posedge clk_i) begin
    if (!rst_ni) begin
      active_q  <= 1'b0;
      word_q    <= '0;
      col_q     <= '0;
      row_q     <= '0;
      limit_q   <= RowWidth'(2);
    end else begin
      limit_q <= start_i ? RowWidth'(2) : read_row_i + RowWidth'(2);
      if (start_i) begin
        active_q    <= 1'b1;
        word_q      <= '0;
        col_q       <= '0;
        row_q       <= '0;
        cols_left_q <= width_i;
        rows_left_q <= height_i;
      end else if (take) begin
        if (last_word) begin
          word_q <= '0;
          if (last_col) begin
            col_q       <= '0;
            cols_left_q <= width_i;
            row_q       <= row_q + 1'b1;
            rows_left_q <= rows_left_q - DimWidth'(grid_size_i);
            if (last_row) active_q <= 1'b0;
          end else begin
            col_q       <= col_q + 1'b1;
            cols_left_q <= cols_left_q - DimWidth'(grid_size_i);
          end
        end else begin
          word_q <= word_q + 1'b1;
        end
      end
    end
  end

  always_ff @(posedge clk_i) begin
    if (take && last_word) mem[{row_q[0], col_q}] <= cell_word[NumDisp-1:0];
    if (rd_en_i) rd_q <= mem[{rd_bank_i, rd_col_i}];
  end

  assign mask_o = rd_q;

  // The writer never overruns the bank the reader may still use.
  `ELAS_ASSERT(a_no_overrun, take |-> (RowWidth+1)'(row_q) <= (RowWidth+1)'(read_row_i) + (RowWidth+1)'(1))
  `ELAS_ASSERT(a_limit, row_q <= limit_q)
endmodule
