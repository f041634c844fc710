// redundancy_check: F3 backward-only redundancy (SPEC §5) at one pixel per
// enabled cycle. A consistent point (x, y) is kept unless a KEPT point at
// (x - j, y) or (x, y - j), j = 1..REDUN_DIST, has |d' - d| <= REDUN_THRESH.
// The row check is a one-cycle recurrence on the last RedunDistMax
// decisions; the column check reads the decisions of the RedunDistMax rows
// above from a line_buffer (LateData: the decision is written back the cycle
// after its column was read). REDUN_DIST = 0 keeps every consistent point.
//
// Parameters: RedunDistMax (>= 1), MaxWidth (power of two), XW, YW, YOff
//             (row coordinates carry +YOff), InfoWidth (side band).
// Ports:      c_valid_i / c_d_i at (x_i, y_i), one raster position per
//               enabled cycle (outside the image with c_valid_i = 0);
//             dist_i (<= RedunDistMax), thresh_i — registers;
//             k_valid_o / k_d_o at (x_o, y_o) with info_o: the kept map.
// Latency:    3 enabled cycles.
module redundancy_check #(
  parameter int unsigned RedunDistMax = 8,
  parameter int unsigned MaxWidth     = 2048,
  parameter int unsigned XW           = 12,
  parameter int unsigned YW           = 13,
  parameter int unsigned YOff         = 32,
  parameter int unsigned InfoWidth    = 1,
  parameter int unsigned DistWidth    = $clog2(RedunDistMax + 1)
) (
  input  logic                 clk_i,
  input  logic                 en_i,
  input  logic                 c_valid_i,
  input  logic [7:0]           c_d_i,
  input  logic [XW-1:0]        x_i,
  input  logic [YW-1:0]        y_i,
  input  logic [InfoWidth-1:0] info_i,
  input  logic [DistWidth-1:0] dist_i,
  input  logic [7:0]           thresh_i,
  output logic                 k_valid_o,
  output logic [7:0]           k_d_o,
  output logic [XW-1:0]        x_o,
  output logic [YW-1:0]        y_o,
  output logic [InfoWidth-1:0] info_o
);
  localparam int unsigned R  = RedunDistMax;
  localparam int unsigned EW = 9;   // {kept, d}
  localparam int unsigned AW = $clog2(MaxWidth);

  // |v - d| <= REDUN_THRESH as lo <= v <= hi (lo[8]: d - thresh < 0)
  function automatic logic in_band(input logic [7:0] v, input logic [8:0] lo, input logic [8:0] hi);
    in_band = (lo[8] || v >= lo[7:0]) && 9'(v) <= hi;
  endfunction

  // ---- stage 0: the point and its band d -+ REDUN_THRESH, registered so
  // that no compare starts from an adder in the same cycle.
  logic                 p_valid_q;
  logic [7:0]           p_d_q;
  logic [8:0]           p_lo_q, p_hi_q;   // p_lo_q[8]: d - thresh < 0
  logic [XW-1:0]        p_x_q;
  logic [YW-1:0]        p_y_q;
  logic [InfoWidth-1:0] p_info_q;
  logic [R-1:0]         use_q;     // j = 1..R enabled (j <= dist)
  always_ff @(posedge clk_i) begin
    if (en_i) begin
      p_valid_q <= c_valid_i;
      p_d_q     <= c_d_i;
      p_lo_q    <= 9'(c_d_i) - 9'(thresh_i);
      p_hi_q    <= 9'(c_d_i) + 9'(thresh_i);
      p_x_q     <= x_i;
      p_y_q     <= y_i;
      p_info_q  <= info_i;
    end
  end
  always_ff @(posedge clk_i) begin
    for (int j = 1; j <= R; j++) use_q[j-1] <= DistWidth'(j) <= dist_i;
  end

  // ---- stage 1: rows above (element R - j = row y - j), the point itself
  logic [(R+1)*EW-1:0] col;
  logic [EW-1:0]       k_now;
  line_buffer #(.DataWidth(EW), .Rows(R), .Depth(MaxWidth), .LateData(1'b1)) u_lb (
    .clk_i, .en_i, .addr_i(p_x_q[AW-1:0]), .data_i(k_now), .col_o(col));

  logic                 c_valid_q;
  logic [7:0]           c_d_q;
  logic [8:0]           lo_q, hi_q;
  logic [XW-1:0]        x_q;
  logic [YW-1:0]        y_q;
  logic [InfoWidth-1:0] info_q;
  logic [R*EW-1:0]      hs_q;      // this row's decisions, [(j-1)*EW] = (x - j, y)
  logic [R-1:0]         near_d, near_q;

  // The row comparisons |d(x - j) - d(x)| <= REDUN_THRESH do not depend on
  // the decisions, so they are made one cycle early (against the point in
  // stage 0 and the disparities already in the pipeline: d(x - 1) is c_d_q,
  // d(x - j) for j >= 2 is in hs_q). Only the AND with the kept bits stays
  // in the one-cycle recurrence, which is then two LUT levels deep.
  always_comb begin
    for (int j = 1; j <= R; j++) begin
      logic [7:0] dj;
      dj = (j == 1) ? c_d_q : hs_q[(j-2)*EW +: 8];
      near_d[j-1] = use_q[j-1] && p_x_q >= XW'(j) && in_band(dj, p_lo_q, p_hi_q);
    end
  end

  always_ff @(posedge clk_i) begin
    if (en_i) begin
      c_valid_q <= p_valid_q;
      c_d_q     <= p_d_q;
      lo_q      <= p_lo_q;
      hi_q      <= p_hi_q;
      x_q       <= p_x_q;
      y_q       <= p_y_q;
      info_q    <= p_info_q;
      near_q    <= near_d;
    end
  end

  logic hit;
  always_comb begin
    hit = 1'b0;
    for (int j = 1; j <= R; j++) begin
      logic [EW-1:0] v;
      v = col[(R-j)*EW +: EW];
      if (near_q[j-1] && hs_q[(j-1)*EW + 8]) hit = 1'b1;
      if (use_q[j-1] && v[8] && y_q >= YW'(YOff + j) && in_band(v[7:0], lo_q, hi_q)) hit = 1'b1;
    end
    k_now = {c_valid_q && !hit, c_d_q};
  end

  // ---- stage 2: the decision
  logic                 k_valid_q;
  logic [7:0]           k_d_q;
  logic [XW-1:0]        xo_q;
  logic [YW-1:0]        yo_q;
  logic [InfoWidth-1:0] infoo_q;
  always_ff @(posedge clk_i) begin
    if (en_i) begin
      if (R > 1) hs_q <= {hs_q[(R-1)*EW-1:0], k_now};
      else       hs_q <= (R*EW)'(k_now);
      k_valid_q <= k_now[8];
      k_d_q     <= c_d_q;
      xo_q      <= x_q;
      yo_q      <= y_q;
      infoo_q   <= info_q;
    end
  end
  assign k_valid_o = k_valid_q;
  assign k_d_o     = k_d_q;
  assign x_o       = xo_q;
  assign y_o       = yo_q;
  assign info_o    = infoo_q;

`ifndef SYNTHESIS
  latency_check #(.Width(InfoWidth), .Latency(elas_latency_pkg::redundancy_check_latency(RedunDistMax))) u_latency (
    .clk_i, .en_i, .in_i(info_i), .out_i(info_o));
`endif

  logic [EW-1:0] col_top_unused;  // element R: the point itself (LateData)
  assign col_top_unused = col[R*EW +: EW];
endmodule
