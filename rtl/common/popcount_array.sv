// popcount_array: population counts of Lanes vectors of Width bits each, one
// set per enabled cycle, with the adder tree in DSP48E1 slices instead of
// LUTs. Level A (LUTs) adds each bit triple with a full adder — a 6-input
// cone per output when the bits are an XOR of two registered vectors, so
// the XOR folds into the same LUT, and the cheapest LUT work per input bit.
// Its 2-bit sums then go through ceil(log2(ceil(Width/3))) SIMD stages:
// stage s adds value i and value i + n_s of every lane into a field of
// w_s = min(2 + s, OutWidth) bits, all lanes' fields in one simd_add
// (floor(48 / w_s) fields per DSP slice); every field is wide enough for its
// sum, so no carry ever crosses into the next field. The packing between
// stages is wiring.
//
// Parameters: Lanes, Width (>= 4), UserWidth (side band, same latency).
// Ports:      en_i — advance; bits_i[l*Width +: Width] — lane l;
//             count_o[l*OutWidth +: OutWidth] — its population count;
//             user_i / user_o.
// Latency:    1 + Stages enabled cycles (Width 80: 6; Width 24: 4); the
//             level-A sums are registered in the first stage's DSP input
//             registers.
// No reset (pure datapath).
module popcount_array #(
  parameter int unsigned Lanes     = 128,
  parameter int unsigned Width     = 80,
  parameter int unsigned UserWidth = 1,
  parameter int unsigned OutWidth  = $clog2(Width + 1)
) (
  input  logic                      clk_i,
  input  logic                      en_i,
  input  logic [Lanes*Width-1:0]    bits_i,
  input  logic [UserWidth-1:0]      user_i,
  output logic [Lanes*OutWidth-1:0] count_o,
  output logic [UserWidth-1:0]      user_o
);
  localparam int unsigned NA     = (Width + 2) / 3;   // level-A sums per lane
  localparam int unsigned Stages = $clog2(NA);

  // values per lane after stage s, and their field width
  function automatic int unsigned n_at(input int unsigned s);
    int unsigned n;
    n = NA;
    for (int unsigned k = 0; k < s; k++) n = (n + 1) / 2;
    n_at = n;
  endfunction
  function automatic int unsigned w_at(input int unsigned s);
    w_at = (2 + s > OutWidth) ? OutWidth : 2 + s;
  endfunction

  // ---- level A: 2-bit sums of bit triples (n, n + NA, n + 2 NA) per lane
  logic [Lanes*NA*2-1:0] va;
  for (genvar l = 0; l < Lanes; l++) begin : g_lane
    logic [3*NA-1:0] b;
    logic [NA-1:0]   s, c;
    assign b = (3*NA)'(bits_i[l*Width +: Width]);
    assign s = b[0 +: NA] ^ b[NA +: NA] ^ b[2*NA +: NA];
    assign c = (b[0 +: NA] & b[NA +: NA]) | (b[0 +: NA] & b[2*NA +: NA]) | (b[NA +: NA] & b[2*NA +: NA]);
    for (genvar n = 0; n < NA; n++) begin : g_v
      assign va[(l*NA + n)*2 +: 2] = {c[n], s[n]};
    end
  end

  // ---- SIMD stages
  for (genvar st = 1; st <= Stages; st++) begin : g_st
    localparam int unsigned NIn   = n_at(st - 1);
    localparam int unsigned NOut  = n_at(st);
    localparam int unsigned WIn   = w_at(st - 1);
    localparam int unsigned WOut  = w_at(st);
    logic [Lanes*NIn*WIn-1:0]   vin;
    logic [Lanes*NOut*WOut-1:0] opa, opb, vout;
    logic [UserWidth-1:0]       uin, u_q;

    if (st == 1) begin : g_first
      assign vin = va;
      assign uin = user_i;
    end else begin : g_next
      assign vin = g_st[st-1].vout;
      assign uin = g_st[st-1].u_q;
    end

    // field l * NOut + i = value i + value i + NOut of lane l
    always_comb begin
      opa = '0;
      opb = '0;
      for (int l = 0; l < Lanes; l++) begin
        for (int i = 0; i < NOut; i++) begin
          opa[(l*NOut + i)*WOut +: WOut] = WOut'(vin[(l*NIn + i)*WIn +: WIn]);
          if (i + NOut < NIn) opb[(l*NOut + i)*WOut +: WOut] = WOut'(vin[(l*NIn + i + NOut)*WIn +: WIn]);
        end
      end
    end

    simd_add #(.Fields(Lanes * NOut), .Width(WOut), .InReg(st == 1)) u_add (
      .clk_i, .en_i, .a_i(opa), .b_i(opb), .sum_o(vout));

    // side band: one register per slice register on the way
    if (st == 1) begin : g_u2
      logic [UserWidth-1:0] u1_q;
      always_ff @(posedge clk_i) begin
        if (en_i) begin
          u1_q <= uin;
          u_q  <= u1_q;
        end
      end
    end else begin : g_u1
      always_ff @(posedge clk_i) begin
        if (en_i) u_q <= uin;
      end
    end
  end

  assign count_o = g_st[Stages].vout;
  assign user_o  = g_st[Stages].u_q;
endmodule
