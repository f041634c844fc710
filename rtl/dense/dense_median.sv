// dense_median: the MEDIAN stage at the dense core's output (MEDIAN = 3,
// docs/spec-decisions.md): the 3x3 median of the DISP16 frame with invalid
// pixels, and pixels outside the frame, counted as the lowest value. Keys:
// invalid = 0, a valid word v = {1, v}; a median of key 0 is invalid.
//
// The input is the core's output stream in steps: the W*H pixels of a frame
// arrive as consecutive steps with in_emit_i set, followed by steps without
// (the core keeps stepping until this stage has emitted the frame's last
// pixel). Input t of the frame (t = 0 at its first pixel) completes the
// window of centre t - W - 1, which leaves 1 + Latency steps later, so
// the stage adds W + 1 + Latency steps to a frame. Rows above the frame
// (stale line buffer rows) and the row below it (steps after the frame,
// written as key 0) read as invalid.
//
// Parameters: MaxWidth (power of two), DispWidth (bits of d).
// Ports:      start_i — a frame starts: W, H are sampled, the position
//                       counters restart and wait for the first in_emit_i
//                       (which must not be a stale beat: the caller gates it);
//             en_i — step; in_emit_i, in_ok_i (valid, otherwise invalid),
//             in_value_i (16 d + f) — the pixel of this step;
//             out_emit_o, out_last_o, out_word_o (DISP16, 0xFFFF invalid).
// Latency:    out_* describe the centre whose window closed Latency + 1
//             steps earlier; see above.
module dense_median #(
  parameter int unsigned MaxWidth  = 2048,
  parameter int unsigned DispWidth = 7,
  parameter int unsigned DimWidth  = 13,
  parameter int unsigned ValWidth  = DispWidth + 4
) (
  input  logic                 clk_i,
  input  logic                 rst_ni,
  input  logic                 start_i,
  input  logic [DimWidth-1:0]  width_i,
  input  logic [DimWidth-1:0]  height_i,
  input  logic                 en_i,
  input  logic                 in_emit_i,
  input  logic                 in_ok_i,
  input  logic [ValWidth-1:0]  in_value_i,
  output logic                 out_emit_o,
  output logic                 out_last_o,
  output logic [15:0]          out_word_o
);
  localparam int unsigned KeyWidth = ValWidth + 1;
  localparam int unsigned XWidth   = $clog2(MaxWidth);

  // ---- input position t = (ix, iy) of the frame ------------------------------
  logic [DimWidth-1:0] wm1_q, hp1_q, ix_q, iy_q;
  logic                run_q;           // between the first pixel and the last centre
  logic                counting;
  logic                ix_last, centre_valid, centre_last;
  assign counting = run_q || in_emit_i;
  assign ix_last  = ix_q == wm1_q;
  // Centre t - W - 1 exists for t >= W + 1 and is the last one at
  // t = W*H + W, i.e. (ix, iy) = (0, H + 1), where counting stops.
  assign centre_last  = iy_q == hp1_q && ix_q == '0;
  assign centre_valid = counting && (iy_q >= DimWidth'(2) || (iy_q == DimWidth'(1) && ix_q != '0)) &&
                        (iy_q != hp1_q || ix_q == '0);

  always_ff @(posedge clk_i) begin
    if (!rst_ni) begin
      run_q <= 1'b0;
    end else if (start_i) begin
      run_q <= 1'b0;
      ix_q  <= '0;
      iy_q  <= '0;
      wm1_q <= width_i - 1'b1;
      hp1_q <= height_i + 1'b1;
    end else if (en_i && counting) begin
      run_q <= !centre_last;
      if (ix_last) begin
        ix_q <= '0;
        iy_q <= iy_q + 1'b1;
      end else begin
        ix_q <= ix_q + 1'b1;
      end
    end
  end

  // ---- two rows of keys, the column of this input -----------------------------
  logic [KeyWidth-1:0]   key;
  logic [3*KeyWidth-1:0] col, col_m;
  assign key = in_emit_i && in_ok_i ? {1'b1, in_value_i} : '0;
  line_buffer #(.DataWidth(KeyWidth), .Rows(2), .Depth(MaxWidth)) u_lines (
    .clk_i, .en_i, .addr_i(XWidth'(ix_q)), .data_i(key), .col_o(col)
  );

  // Flags of the column, registered to meet col (line_buffer latency 1):
  // rows iy - 2 and iy - 1 above the frame, first/last column, centre.
  logic       top2_q, top1_q, first_q, last_q;
  logic [1:0] cflags_q;   // {centre_valid, centre_last}
  always_ff @(posedge clk_i) begin
    if (en_i) begin
      top2_q   <= iy_q < DimWidth'(2);
      top1_q   <= iy_q == '0;
      first_q  <= ix_q == '0;
      last_q   <= ix_last;
      cflags_q <= {centre_valid, centre_last};
    end
  end
  assign col_m = {col[2*KeyWidth +: KeyWidth],
                  top1_q ? KeyWidth'(0) : col[KeyWidth +: KeyWidth],
                  top2_q ? KeyWidth'(0) : col[0 +: KeyWidth]};

  logic [KeyWidth-1:0] med;
  logic [1:0]          oflags;
  median3x3 #(.DataWidth(KeyWidth), .Fill(0), .UserWidth(2)) u_med (
    .clk_i, .en_i, .col_i(col_m), .first_i(first_q), .last_i(last_q), .user_i(cflags_q),
    .med_o(med), .user_o(oflags)
  );

  // Stale flags after reset are the caller's (its warm-up gate).
  assign out_emit_o = oflags[1];
  assign out_last_o = oflags[1] && oflags[0];
  assign out_word_o = med[KeyWidth-1] ? 16'(med[ValWidth-1:0]) : 16'hFFFF;
endmodule
