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

  logic [3*NA-1:0]       bits_pad;
  logic [2*NA-1:0]       sum_a;
  logic [OutWidth*NB-1:0] sum_b_d, sum_b_q;
  logic [UserWidth-1:0]  user_b_q;

  assign bits_pad = (3*NA)'(bits_i);

  // Level A: full adder per 3 bits. Level B: three 2-bit sums -> 4 bits,
  // written as explicit full/half adders so that synthesis maps each output
  // bit to one 6-input LUT instead of a carry chain.
  logic [2*3*NB-1:0] sum_a_pad;
  assign sum_a_pad = (2*3*NB)'(sum_a);

  always_comb begin
    for (int n = 0; n < NA; n++) begin
      sum_a[2*n]   = bits_pad[3*n] ^ bits_pad[3*n+1] ^ bits_pad[3*n+2];
      sum_a[2*n+1] = (bits_pad[3*n] & bits_pad[3*n+1]) | (bits_pad[3*n] & bits_pad[3*n+2]) |
                     (bits_pad[3*n+1] & bits_pad[3*n+2]);
    end
  end

  always_comb begin
    for (int n = 0; n < NB; n++) begin
      logic s0, s1, s2, c0, c1, c2, p0, p1, q0, q1, r0, r1, t0, t1;
      {c0, s0} = sum_a_pad[6*n +: 2];
      {c1, s1} = sum_a_pad[6*n+2 +: 2];
      {c2, s2} = sum_a_pad[6*n+4 +: 2];
      p0 = s0 ^ s1 ^ s2;                                   // weight 1
      p1 = (s0 & s1) | (s0 & s2) | (s1 & s2);              // weight 2
      q0 = c0 ^ c1 ^ c2;                                   // weight 2
      q1 = (c0 & c1) | (c0 & c2) | (c1 & c2);              // weight 4
      r0 = q0 ^ p1;                                        // weight 2
      r1 = q0 & p1;                                        // weight 4
      t0 = q1 ^ r1;                                        // weight 4
      t1 = q1 & r1;                                        // weight 8
      sum_b_d[OutWidth*n +: OutWidth] = OutWidth'({t1, t0, r0, p0});
    end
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
