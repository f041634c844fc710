// consistency_window: F3 consistency (SPEC §5) at one pixel per enabled
// cycle. Keeps 2Q rows of the support map (valid + 8-bit d) in a
// line_buffer, slides a (2Q+1)^2 window over it and counts, for the window
// centre, the present neighbours inside the image with |d' - d| <=
// INCON_THRESH (the centre included); consistent iff count >= MIN_SUPPORT.
//
// Parameters: Q (INCON_WIN, >= 1), MaxWidth (line RAM depth, power of two),
//             XW, YW (coordinate widths), YOff (row coordinates carry +YOff,
//             so rows above the image are >= 0), InfoWidth (side band).
// Ports:      s_valid_i / s_d_i at map position (x_i, y_i): one position per
//               enabled cycle in raster order (outside the image too, with
//               s_valid_i = 0); info_i travels with that position.
//             Registers (stable during a frame; derived values are
//             registered here, one cycle after a change): w_i = W, h_i = H,
//             thresh_i, min_support_i.
//             c_valid_o / c_d_o — result for the window centre (x_o, y_o) =
//               the input position Q rows and Q columns earlier (wrapping
//               to the previous row); info_o = info of the input position
//               that completed the window (not of the centre).
// Latency:    7 enabled cycles.
module consistency_window #(
  parameter int unsigned Q         = 4,
  parameter int unsigned MaxWidth  = 2048,
  parameter int unsigned XW        = 12,
  parameter int unsigned YW        = 13,
  parameter int unsigned YOff      = 32,
  parameter int unsigned InfoWidth = 1
) (
  input  logic                 clk_i,
  input  logic                 en_i,
  input  logic                 s_valid_i,
  input  logic [7:0]           s_d_i,
  input  logic [XW-1:0]        x_i,
  input  logic [YW-1:0]        y_i,
  input  logic [InfoWidth-1:0] info_i,
  input  logic [XW-1:0]        w_i,
  input  logic [XW-1:0]        h_i,
  input  logic [7:0]           thresh_i,
  input  logic [7:0]           min_support_i,
  output logic                 c_valid_o,
  output logic [7:0]           c_d_o,
  output logic [XW-1:0]        x_o,
  output logic [YW-1:0]        y_o,
  output logic [InfoWidth-1:0] info_o
);
  localparam int unsigned N   = 2 * Q + 1;
  localparam int unsigned EW  = 9;              // {valid, d}
  localparam int unsigned AW  = $clog2(MaxWidth);
  localparam int unsigned CW  = $clog2(N * N + 1);
  localparam int unsigned TW  = 1 + 8 + XW + YW + InfoWidth;

  // Derived registers.
  logic [XW-1:0] w_q_q;     // W - Q (wrap of the centre column)
  logic [XW:0]   xlim_q [0:N-1];  // window column k inside iff cx <= W - 1 + Q - k
  logic [YW:0]   ylim_q [0:N-1];  // window row k inside iff cy <= YOff + H - 1 + Q - k
  always_ff @(posedge clk_i) begin
    w_q_q <= w_i - XW'(Q);
    for (int k = 0; k < N; k++) begin
      xlim_q[k] <= (XW+1)'(w_i) + (XW+1)'(Q) - (XW+1)'(k + 1);
      ylim_q[k] <= (YW+1)'(YOff) + (YW+1)'(h_i) + (YW+1)'(Q) - (YW+1)'(k + 1);
    end
  end

  // ---- stage 1: line buffer read; centre position
  logic [(N)*EW-1:0] col;
  line_buffer #(.DataWidth(EW), .Rows(N - 1), .Depth(MaxWidth)) u_lb (
    .clk_i, .en_i, .addr_i(x_i[AW-1:0]), .data_i({s_valid_i, s_d_i}), .col_o(col));

  logic [XW-1:0] cx_d, cx1_q, cx2_q;
  logic [YW-1:0] cy_d, cy1_q, cy2_q;
  logic [InfoWidth-1:0] info1_q, info2_q;
  always_comb begin
    if (x_i >= XW'(Q)) begin
      cx_d = x_i - XW'(Q);
      cy_d = y_i - YW'(Q);
    end else begin
      cx_d = x_i + w_q_q;
      cy_d = y_i - YW'(Q + 1);
    end
  end

  // ---- stage 2: window; masks of the rows / columns inside the image
  logic [N*N*EW-1:0] win;
  window_regs #(.DataWidth(EW), .Rows(N), .Cols(N)) u_win (
    .clk_i, .en_i, .col_i(col), .win_o(win));

  logic [N-1:0] row_ok_q, col_ok_q;
  logic [7:0]   lo_q;         // centre d - thresh (if not negative)
  logic [8:0]   hi_q;         // centre d + thresh
  logic         lo_neg_q;     // d < thresh
  logic [7:0]   cen_d;
  logic         cen_v;
  assign {cen_v, cen_d} = win[(Q*N + Q)*EW +: EW];

  always_ff @(posedge clk_i) begin
    if (en_i) begin
      cx1_q   <= cx_d;
      cy1_q   <= cy_d;
      info1_q <= info_i;
      cx2_q   <= cx1_q;
      cy2_q   <= cy1_q;
      info2_q <= info1_q;
      for (int k = 0; k < N; k++) begin
        // row cy + k - Q inside 0..H-1; column cx + k - Q inside 0..W-1
        // (comparisons with constants and registers only: no adder in the path)
        row_ok_q[k] <= cy1_q >= YW'(YOff + Q - k) && (YW+1)'(cy1_q) <= ylim_q[k];
        col_ok_q[k] <= (k >= Q || cx1_q >= XW'(Q - k)) && (XW+1)'(cx1_q) <= xlim_q[k];
      end
      // The element right of the centre becomes the centre at the next shift.
      lo_neg_q <= win[(Q*N + Q + 1)*EW +: 8] < thresh_i;
      lo_q     <= win[(Q*N + Q + 1)*EW +: 8] - thresh_i;
      hi_q     <= 9'(win[(Q*N + Q + 1)*EW +: 8]) + 9'(thresh_i);
    end
  end

  // ---- stage 3: one match bit per window element
  logic [N*N-1:0] match_q;
  logic [TW-1:0]  t3_q, t6;

  always_ff @(posedge clk_i) begin
    if (en_i) begin
      for (int i = 0; i < N; i++)
        for (int j = 0; j < N; j++) begin
          logic       v;
          logic [7:0] e;
          v = win[(i*N + j)*EW + 8];
          e = win[(i*N + j)*EW +: 8];
          match_q[i*N + j] <= v && row_ok_q[i] && col_ok_q[j] && (lo_neg_q || e >= lo_q) && 9'(e) <= hi_q;
        end
      t3_q <= {cen_v, cen_d, cx2_q, cy2_q, info2_q};
    end
  end

  // ---- stage 4..6: count
  logic [CW-1:0] count;
  popcount #(.Width(N * N), .AddLevels(2), .UserWidth(TW)) u_count (
    .clk_i, .en_i, .bits_i(match_q), .user_i(t3_q), .count_o(count), .user_o(t6));

  // ---- stage 7: the decision
  logic                 c_valid_q;
  logic [7:0]           c_d_q;
  logic [XW-1:0]        x_q;
  logic [YW-1:0]        y_q;
  logic [InfoWidth-1:0] info_q;
  always_ff @(posedge clk_i) begin
    if (en_i) begin
      c_valid_q <= t6[TW-1] && 16'(count) >= 16'(min_support_i);
      {c_d_q, x_q, y_q, info_q} <= t6[TW-2:0];
    end
  end
  assign c_valid_o = c_valid_q;
  assign c_d_o     = c_d_q;
  assign x_o       = x_q;
  assign y_o       = y_q;
  assign info_o    = info_q;

`ifndef SYNTHESIS
  latency_check #(.Width(InfoWidth), .Latency(elas_latency_pkg::consistency_window_latency(Q))) u_latency (
    .clk_i, .en_i, .in_i(info_i), .out_i(info_o));
`endif
endmodule
