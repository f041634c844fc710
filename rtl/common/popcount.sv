// popcount: pipelined population count of a Width-bit vector, built so that
// each LUT level does useful work: level A adds groups of 3 bits (a 6-input
// cone per output bit when the input is an XOR of two registered vectors, so
// the XOR folds into the same LUT), level B adds groups of three 2-bit
// values (6 inputs again), then a binary adder tree. Registered after level B
// and after every AddLevels adder levels (and at the end).
//
// Parameters: Width     — input bits (>= 1);
//             AddLevels — binary adder levels per pipeline stage (>= 1);
//             UserWidth — side-band bits carried with the same latency.
// Ports:      en_i — advance; bits_i, user_i — input; count_o (OutWidth =
//             $clog2(Width+1) bits), user_o — registered outputs.
// Latency:    1 + ceil(clog2(ceil(ceil(Width/3)/3)) / AddLevels) enabled
//             cycles (Width 80, AddLevels 2: 3; Width 24: 2). Use user_i/user_o
//             to carry whatever must stay aligned with the count.
// No reset (pure datapath).
module popcount #(
  parameter int unsigned Width     = 80,
  parameter int unsigned AddLevels = 2,
  parameter int unsigned UserWidth = 1,
  parameter int unsigned OutWidth  = $clog2(Width + 1)
) (
  input  logic                 clk_i,
  input  logic                 en_i,
  input  logic [Width-1:0]     bits_i,
  input  logic [UserWidth-1:0] user_i,
  output logic [OutWidth-1:0]  count_o,
  output logic [UserWidth-1:0] user_o
);
  localparam int unsigned NA = (Width + 2) / 3;       // 2-bit sums
  localparam int unsigned NB = (NA + 2) / 3;          // 4-bit sums
  localparam int unsigned Levels = $clog2(NB);        // binary adder levels

  // Level A: a full adder per bit triple (n, n + NA, n + 2 NA). Level B:
  // three 2-bit sums (m, m + NB, m + 2 NB) -> 4 bits with explicit full and
  // half adders, so that synthesis maps each output bit to one 6-input LUT
  // instead of a carry chain. Both are written as whole-vector operations
  // (bit-sliced), which also keeps the simulation model small and fast.
  logic [3*NA-1:0]        bits_pad;
  logic [NA-1:0]          sa, ca;            // level A: weight 1, weight 2
  logic [3*NB-1:0]        sa_pad, ca_pad;
  logic [NB-1:0]          p0, p1, q0, q1, r0, r1, t0, t1;
  logic [OutWidth*NB-1:0] sum_b_d, sum_b_q;
  logic [UserWidth-1:0]   user_b_q;

  assign bits_pad = (3*NA)'(bits_i);
  assign sa = bits_pad[0 +: NA] ^ bits_pad[NA +: NA] ^ bits_pad[2*NA +: NA];
  assign ca = (bits_pad[0 +: NA] & bits_pad[NA +: NA]) | (bits_pad[0 +: NA] & bits_pad[2*NA +: NA]) |
              (bits_pad[NA +: NA] & bits_pad[2*NA +: NA]);
  assign sa_pad = (3*NB)'(sa);
  assign ca_pad = (3*NB)'(ca);
  // weight 1: p0; weight 2: p1 + q0 -> r0 (+ carry r1); weight 4: q1 + r1 -> t0, t1
  assign p0 = sa_pad[0 +: NB] ^ sa_pad[NB +: NB] ^ sa_pad[2*NB +: NB];
  assign p1 = (sa_pad[0 +: NB] & sa_pad[NB +: NB]) | (sa_pad[0 +: NB] & sa_pad[2*NB +: NB]) |
              (sa_pad[NB +: NB] & sa_pad[2*NB +: NB]);
  assign q0 = ca_pad[0 +: NB] ^ ca_pad[NB +: NB] ^ ca_pad[2*NB +: NB];
  assign q1 = (ca_pad[0 +: NB] & ca_pad[NB +: NB]) | (ca_pad[0 +: NB] & ca_pad[2*NB +: NB]) |
              (ca_pad[NB +: NB] & ca_pad[2*NB +: NB]);
  assign r0 = q0 ^ p1;
  assign r1 = q0 & p1;
  assign t0 = q1 ^ r1;
  assign t1 = q1 & r1;
  always_comb begin
    for (int n = 0; n < NB; n++) sum_b_d[OutWidth*n +: OutWidth] = OutWidth'({t1[n], t0[n], r0[n], p0[n]});
  end

  always_ff @(posedge clk_i) begin
    if (en_i) begin
      sum_b_q  <= sum_b_d;
      user_b_q <= user_i;
    end
  end

  // Binary tree: level l has ceil(NB / 2^l) values; each level reads the
  // previous one (level 0 = sum_b_q).
  for (genvar l = 1; l <= Levels; l++) begin : g_lvl
    localparam int unsigned NIn  = (NB + (1 << (l - 1)) - 1) >> (l - 1);
    localparam int unsigned NOut = (NB + (1 << l) - 1) >> l;
    localparam bit          Reg  = (l % AddLevels == 0) || (l == Levels);
    logic [OutWidth*NIn-1:0]  vin;
    logic [UserWidth-1:0]     uin;
    logic [OutWidth*NOut-1:0] vd, v;
    logic [UserWidth-1:0]     u;
    if (l == 1) begin : g_first
      assign vin = sum_b_q;
      assign uin = user_b_q;
    end else begin : g_next
      assign vin = g_lvl[l-1].v;
      assign uin = g_lvl[l-1].u;
    end
    always_comb begin
      for (int n = 0; n < NOut; n++)
        if (2*n + 1 < NIn) vd[OutWidth*n +: OutWidth] = vin[OutWidth*2*n +: OutWidth] + vin[OutWidth*(2*n+1) +: OutWidth];
        else               vd[OutWidth*n +: OutWidth] = vin[OutWidth*2*n +: OutWidth];
    end
    if (Reg) begin : g_reg
      logic [OutWidth*NOut-1:0] v_q;
      logic [UserWidth-1:0]     u_q;
      always_ff @(posedge clk_i) begin
        if (en_i) begin
          v_q <= vd;
          u_q <= uin;
        end
      end
      assign v = v_q;
      assign u = u_q;
    end else begin : g_comb
      assign v = vd;
      assign u = uin;
    end
  end

  if (Levels == 0) begin : g_flat
    assign count_o = sum_b_q[OutWidth-1:0];
    assign user_o  = user_b_q;
  end else begin : g_tree
    assign count_o = g_lvl[Levels].v;
    assign user_o  = g_lvl[Levels].u;
  end
endmodule
