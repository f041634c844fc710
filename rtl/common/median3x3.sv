// median3x3: streaming 3x3 median of a raster stream fed one column of three
// pixels per enabled cycle (e.g. line_buffer's col_o with Rows = 2).
//
// Each column is sorted once when it enters (three compare-exchanges); the
// median of the window of sorted columns (lo, mid, hi each) is
// med3(max of the lo, med3 of the mid, min of the hi), exact for 3x3 (every
// 0/1 input, hence every input, gives the 5th smallest). The window never
// spans a row end: a column flagged first_i (x = 0) has no left neighbour
// and one flagged last_i (x = W - 1) no right neighbour; the missing column
// reads as Fill in all three rows. Rows outside the frame are the caller's:
// it presents Fill for them in col_i.
//
// Parameters: DataWidth — bits per value (unsigned compare); Fill — value of
//             a missing column; UserWidth — side band.
// Ports:      col_i — three values of column x, element i at
//                     [i*DataWidth +: DataWidth], row order does not matter;
//             first_i / last_i — column x is the first / last of its row;
//             user_i — travels with the window whose NEWEST column is col_i,
//                      so it describes the centre x - 1 (x - 1 = W - 1 of the
//                      row above when x = 0).
//             med_o, user_o — median of the window centred on column x - 1.
// Latency:    10 enabled cycles from col_i to med_o (registered).
// No reset (pure datapath); the consumer flags stale outputs (user band).
module median3x3 #(
  parameter int unsigned DataWidth = 12,
  parameter int unsigned Fill      = 0,
  parameter int unsigned UserWidth = 1
) (
  input  logic                   clk_i,
  input  logic                   en_i,
  input  logic [3*DataWidth-1:0] col_i,
  input  logic                   first_i,
  input  logic                   last_i,
  input  logic [UserWidth-1:0]   user_i,
  output logic [DataWidth-1:0]   med_o,
  output logic [UserWidth-1:0]   user_o
);
  localparam int unsigned Latency = elas_latency_pkg::median3x3_latency(DataWidth);
  localparam logic [DataWidth-1:0] FillV = DataWidth'(Fill);

  function automatic logic [DataWidth-1:0] min2(input logic [DataWidth-1:0] a, input logic [DataWidth-1:0] b);
    min2 = a < b ? a : b;
  endfunction
  function automatic logic [DataWidth-1:0] max2(input logic [DataWidth-1:0] a, input logic [DataWidth-1:0] b);
    max2 = a < b ? b : a;
  endfunction

  // ---- stages 1..3: sort the column (v0 <= v1 <= v2), flags along ----------
  logic [DataWidth-1:0] s1_q [0:2], s2_q [0:2], s3_q [0:2];
  logic [1:0]           f1_q, f2_q, f3_q;   // {first, last}
  always_ff @(posedge clk_i) begin
    if (en_i) begin
      s1_q[0] <= min2(col_i[0 +: DataWidth], col_i[DataWidth +: DataWidth]);
      s1_q[1] <= max2(col_i[0 +: DataWidth], col_i[DataWidth +: DataWidth]);
      s1_q[2] <= col_i[2*DataWidth +: DataWidth];
      f1_q    <= {first_i, last_i};
      s2_q[0] <= s1_q[0];
      s2_q[1] <= min2(s1_q[1], s1_q[2]);
      s2_q[2] <= max2(s1_q[1], s1_q[2]);
      f2_q    <= f1_q;
      s3_q[0] <= min2(s2_q[0], s2_q[1]);
      s3_q[1] <= max2(s2_q[0], s2_q[1]);
      s3_q[2] <= s2_q[2];
      f3_q    <= f2_q;
    end
  end

  // ---- stage 4: window of sorted columns (old, centre, new) ----------------
  // The columns shift through unchanged; the neighbours as the window sees
  // them are registered beside: Fill for the old one when the column
  // becoming the centre is first, for the new one when it is last.
  logic [DataWidth-1:0] ctr_q [0:2], new_q [0:2], old_v_q [0:2], new_v_q [0:2];
  logic [1:0]           fn_q;                // flags of new_q
  always_ff @(posedge clk_i) begin
    if (en_i) begin
      for (int i = 0; i < 3; i++) begin
        old_v_q[i] <= fn_q[1] ? FillV : ctr_q[i];
        ctr_q[i]   <= new_q[i];
        new_q[i]   <= s3_q[i];
        new_v_q[i] <= fn_q[0] ? FillV : s3_q[i];
      end
      fn_q <= f3_q;
    end
  end

  // ---- stages 5..7: max of lo, med3 of mid, min of hi -------------------------
  logic [DataWidth-1:0] lo5_q, mlo5_q, mhi5_q, hi5_q, lo_new5_q, mid_new5_q, hi_new5_q;
  logic [DataWidth-1:0] lo6_q, mlo6_q, m6_q, hi6_q;
  logic [DataWidth-1:0] l7_q, m7_q, h7_q;
  always_ff @(posedge clk_i) begin
    if (en_i) begin
      lo5_q      <= max2(old_v_q[0], ctr_q[0]);
      mlo5_q     <= min2(old_v_q[1], ctr_q[1]);
      mhi5_q     <= max2(old_v_q[1], ctr_q[1]);
      hi5_q      <= min2(old_v_q[2], ctr_q[2]);
      lo_new5_q  <= new_v_q[0];
      mid_new5_q <= new_v_q[1];
      hi_new5_q  <= new_v_q[2];
      lo6_q      <= max2(lo5_q, lo_new5_q);
      mlo6_q     <= mlo5_q;
      m6_q       <= min2(mhi5_q, mid_new5_q);
      hi6_q      <= min2(hi5_q, hi_new5_q);
      l7_q       <= lo6_q;
      m7_q       <= max2(mlo6_q, m6_q);      // med3(a, b, c) = max(min(a, b), min(max(a, b), c))
      h7_q       <= hi6_q;
    end
  end

  // ---- stages 8..10: med3(l, m, h) --------------------------------------------
  logic [DataWidth-1:0] p8_q, q8_q, h8_q, p9_q, r9_q, med_q;
  always_ff @(posedge clk_i) begin
    if (en_i) begin
      p8_q  <= min2(l7_q, m7_q);
      q8_q  <= max2(l7_q, m7_q);
      h8_q  <= h7_q;
      p9_q  <= p8_q;
      r9_q  <= min2(q8_q, h8_q);
      med_q <= max2(p9_q, r9_q);
    end
  end
  assign med_o = med_q;

  logic [UserWidth-1:0] user_q [1:Latency];
  always_ff @(posedge clk_i) begin
    if (en_i) begin
      user_q[1] <= user_i;
      for (int k = 2; k <= Latency; k++) user_q[k] <= user_q[k-1];
    end
  end
  assign user_o = user_q[Latency];
endmodule
