// popcount_array: Hamming distances popcount(a ^ b) of Lanes pairs of
// Width-bit vectors, one set per enabled cycle, with the adder tree in
// DSP48E1 slices instead of LUTs. Level A adds each XOR triple with a full
// adder (xor_full_adder: two LUT6 per three bit pairs, the cheapest LUT work
// per input bit).
// Its 2-bit sums then go through ceil(log2(ceil(Width/3))) SIMD stages:
// stage s adds value i and value i + n_s of every lane into a field of
// w_s = min(2 + s, OutWidth) bits, all lanes' fields in one simd_add
// (floor(48 / w_s) fields per DSP slice); every field is wide enough for its
// sum, so no carry ever crosses into the next field. The packing between
// stages is wiring.
//
// DspXor = 1 moves level A into DSP logic units too (48 XOR bits per slice,
// then SIMD stages from 1-bit values): no LUT at all, about 2 DSP slices
// per 24-bit lane instead of 0.75.
//
// Parameters: Lanes, Width (>= 4), UserWidth (side band, same latency),
//             DspXor.
// Ports:      en_i — advance; a_i/b_i[l*Width +: Width] — lane l;
//             count_o[l*OutWidth +: OutWidth] — its population count;
//             user_i / user_o.
// Latency:    1 + Stages enabled cycles, Stages = clog2(level-A values per
//             lane): Width 80: 6; Width 24: 4 (DspXor: 1 + clog2(Width),
//             24 bits: 6). Without DspXor the level-A sums are registered in
//             the first stage's DSP input registers.
// No reset (pure datapath).
//
// Synthesis (SYNTHESIS defined) builds the structure above. Simulation uses
// a behavioural model with the same function and latency: the level-A
// values of a lane as a few word operations, each stage-G value (G = 2, or
// 3 with DspXor) one masked $countones of them, the stages above G per lane
// in machine words, the result delayed through Latency enabled registers.
// The structure is thousands of field moves per cycle in Verilator (it was
// four fifths of the dense core's simulation time).
// scripts/check-primitives-equiv.sh proves the two equal (OutWidth at its
// default: every field holds its sum).
module popcount_array #(
  parameter int unsigned Lanes     = 128,
  parameter int unsigned Width     = 80,
  parameter int unsigned UserWidth = 1,
  parameter bit          DspXor    = 1'b0,
  parameter int unsigned OutWidth  = $clog2(Width + 1)
) (
  input  logic                      clk_i,
  input  logic                      en_i,
  input  logic [Lanes*Width-1:0]    a_i,
  input  logic [Lanes*Width-1:0]    b_i,
  input  logic [UserWidth-1:0]      user_i,
  output logic [Lanes*OutWidth-1:0] count_o,
  output logic [UserWidth-1:0]      user_o
);
  localparam int unsigned NA     = DspXor ? Width : (Width + 2) / 3;  // level-A values per lane
  localparam int unsigned WA     = DspXor ? 1 : 2;                    // and their width
  // 1 + Stages enabled cycles (elas_latency_pkg::popcount_array_latency):
  // the tree of Stages adder levels reduces the NA level-A values to one.
  localparam int unsigned Latency = elas_latency_pkg::popcount_array_latency(Width, DspXor);
  localparam int unsigned Stages  = Latency - 1;
  if ((1 << Stages) < NA || (Stages > 0 && (1 << (Stages - 1)) >= NA)) begin : g_bad_latency
    $error("popcount_array: elas_latency_pkg::popcount_array_latency does not match the adder tree");
  end

  // values per lane after stage s, and their field width
  function automatic int unsigned n_at(input int unsigned s);
    int unsigned n;
    n = NA;
    for (int unsigned k = 0; k < s; k++) n = (n + 1) / 2;
    n_at = n;
  endfunction
  function automatic int unsigned w_at(input int unsigned s);
    w_at = (WA + s > OutWidth) ? OutWidth : WA + s;
  endfunction

`ifdef SYNTHESIS
  logic [Lanes*NA*WA-1:0] va;   // level-A values
  logic [UserWidth-1:0]   ua;   // side band aligned with va

  if (DspXor) begin : g_xor
    // ---- level A in DSP logic units: the XOR bits themselves (1 cycle)
    localparam int unsigned NX = (Lanes * Width + 47) / 48;
    logic [NX*48-1:0] xa, xb, xo;
    logic [UserWidth-1:0] ua_q;
    assign xa = (NX*48)'(a_i);
    assign xb = (NX*48)'(b_i);
    for (genvar k = 0; k < NX; k++) begin : g_dsp
      dsp_alu48 #(.InReg(1'b0), .Xor(1'b1)) u_xor (
        .clk_i, .en_i, .a_i(xa[k*48 +: 48]), .b_i(xb[k*48 +: 48]), .sum_o(xo[k*48 +: 48]));
    end
    assign va = xo[Lanes*Width-1:0];
    always_ff @(posedge clk_i) begin
      if (en_i) ua_q <= user_i;
    end
    assign ua = ua_q;
    logic [NX*48-1:0] xo_unused;  // padding of the last slice
    assign xo_unused = xo;
  end else begin : g_lut
    // ---- level A in LUTs: 2-bit sums of the XOR triples (n, n + NA, n + 2 NA),
    // each an xor_full_adder (two LUT6).
    for (genvar l = 0; l < Lanes; l++) begin : g_lane
      logic [3*NA-1:0] a, b;
      assign a = (3*NA)'(a_i[l*Width +: Width]);
      assign b = (3*NA)'(b_i[l*Width +: Width]);
      for (genvar n = 0; n < NA; n++) begin : g_v
        xor_full_adder u_fa (
          .a_i({a[2*NA + n], a[NA + n], a[n]}), .b_i({b[2*NA + n], b[NA + n], b[n]}),
          .s_o(va[(l*NA + n)*2]), .c_o(va[(l*NA + n)*2 + 1]));
      end
    end
    assign ua = user_i;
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
      assign uin = ua;
    end else begin : g_next
      assign vin = g_st[st-1].vout;
      assign uin = g_st[st-1].u_q;
    end

    // field l * NOut + i = value i + value i + NOut of lane l (static
    // wiring: see simd_add)
    for (genvar l = 0; l < Lanes; l++) begin : g_lane
      for (genvar i = 0; i < NOut; i++) begin : g_field
        assign opa[(l*NOut + i)*WOut +: WOut] = WOut'(vin[(l*NIn + i)*WIn +: WIn]);
        if (i + NOut < NIn) begin : g_pair
          assign opb[(l*NOut + i)*WOut +: WOut] = WOut'(vin[(l*NIn + i + NOut)*WIn +: WIn]);
        end else begin : g_odd
          assign opb[(l*NOut + i)*WOut +: WOut] = '0;
        end
      end
    end

    simd_add #(.Fields(Lanes * NOut), .Width(WOut), .InReg(st == 1 && !DspXor)) u_add (
      .clk_i, .en_i, .a_i(opa), .b_i(opb), .sum_o(vout));

    // side band: one register per slice register on the way
    if (st == 1 && !DspXor) begin : g_u2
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
`else
  // ---- simulation: per lane, the same level-A values (DspXor: the XOR
  // bits; else the full adders' sum and carry bits as word operations) and
  // the same tree of additions, every signal of a lane in machine words
  // instead of fields spread over 48-bit slices; then Latency enabled
  // registers.

  logic [Lanes*Width-1:0]    x_all;
  logic [Lanes*OutWidth-1:0] count_d;
  assign x_all = a_i ^ b_i;
  for (genvar l = 0; l < Lanes; l++) begin : g_lane
    logic [NA*WA-1:0] va;   // level-A values
    if (DspXor) begin : g_xor
      assign va = x_all[l*Width +: Width];
    end else begin : g_fa
      logic [3*NA-1:0] x;
      logic [NA-1:0]   s, c;   // 2 c[n] + s[n] = bits n + n + NA + n + 2 NA
      assign x = (3*NA)'(x_all[l*Width +: Width]);
      assign s = x[0 +: NA] ^ x[NA +: NA] ^ x[2*NA +: NA];
      assign c = (x[0 +: NA] & x[NA +: NA]) | (x[0 +: NA] & x[2*NA +: NA]) | (x[NA +: NA] & x[2*NA +: NA]);
      for (genvar n = 0; n < NA; n++) begin : g_v
        assign va[n*2 +: 2] = {c[n], s[n]};
      end
    end
    for (genvar st = 1; st <= Stages; st++) begin : g_st
      localparam int unsigned NIn  = n_at(st - 1);
      localparam int unsigned NOut = n_at(st);
      localparam int unsigned WIn  = w_at(st - 1);
      localparam int unsigned WOut = w_at(st);
      logic [NIn*WIn-1:0]   vin;
      logic [NOut*WOut-1:0] vout;
      if (st == 1) begin : g_first
        assign vin = va;
      end else begin : g_next
        assign vin = g_st[st-1].vout;
      end
      for (genvar i = 0; i < NOut; i++) begin : g_field
        if (i + NOut < NIn) begin : g_pair
          assign vout[i*WOut +: WOut] = WOut'(vin[i*WIn +: WIn]) + WOut'(vin[(i + NOut)*WIn +: WIn]);
        end else begin : g_odd
          assign vout[i*WOut +: WOut] = WOut'(vin[i*WIn +: WIn]);
        end
      end
    end
    assign count_d[l*OutWidth +: OutWidth] = g_st[Stages].vout;
  end

  for (genvar k = 0; k < Latency; k++) begin : g_pipe
    logic [Lanes*OutWidth-1:0] cin, c_q;
    logic [UserWidth-1:0]      uin, u_q;
    if (k == 0) begin : g_first
      assign cin = count_d;
      assign uin = user_i;
    end else begin : g_next
      assign cin = g_pipe[k-1].c_q;
      assign uin = g_pipe[k-1].u_q;
    end
    always_ff @(posedge clk_i) begin
      if (en_i) begin
        c_q <= cin;
        u_q <= uin;
      end
    end
  end
  assign count_o = g_pipe[Latency-1].c_q;
  assign user_o  = g_pipe[Latency-1].u_q;
`endif
endmodule
