// popcount_split: the Hamming distances of popcount_array with the DSP/LUT
// trade-off as a parameter. Lanes 0 .. LutLanes-1 add their XOR triples in
// LUT full adders (popcount_array DspXor = 0), the other lanes XOR in DSP
// logic units (DspXor = 1, no LUT). For 24-bit lanes at D = 128 (Yosys,
// docs/hardware-resources.md) a LUT lane costs 16 LUT6 and about 0.54 DSP
// slice, a DSP lane no LUT and about 1.97 DSP slices: about 11 LUT per DSP
// slice saved, the cheapest trade measured (a SIMD stage in LUT carry-chain
// adders costs 32..45 LUT per slice; docs/rtl-dense.md). Both groups come
// out together, at the DSP-XOR latency: the LUT lanes' counts (and, without
// DSP lanes, the side band) wait in Pad registers, so the caller's pipeline
// does not depend on LutLanes.
//
// Parameters: Lanes, Width (>= 4), UserWidth, LutLanes (0..Lanes),
//             OutWidth.
// Ports:      as popcount_array.
// Latency:    1 + clog2(Width) enabled cycles (Width 24: 6).
// No reset (pure datapath). The behaviour is popcount_array's twice (its
// simulation models); scripts/check-primitives-equiv.sh proves the split
// structure equal to them.
module popcount_split #(
  parameter int unsigned Lanes     = 128,
  parameter int unsigned Width     = 24,
  parameter int unsigned UserWidth = 1,
  parameter int unsigned LutLanes  = 0,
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
  // clamped, so that a bad LutLanes stops at the check below only
  localparam int unsigned LutN     = LutLanes > Lanes ? Lanes : LutLanes;
  localparam int unsigned XorLanes = Lanes - LutN;
  localparam int unsigned LatXor   = elas_latency_pkg::popcount_array_latency(Width, 1'b1);
  localparam int unsigned LatLut   = elas_latency_pkg::popcount_array_latency(Width, 1'b0);
  localparam int unsigned Pad      = LatXor - LatLut;

  if (LutLanes > Lanes || Width < 4) begin : g_bad_split
    $error("popcount_split: LutLanes must be 0..Lanes and Width >= 4");
  end
  if (LatXor != elas_latency_pkg::popcount_split_latency(Width)) begin : g_bad_latency
    $error("popcount_split: elas_latency_pkg::popcount_split_latency is not the DSP-XOR latency");
  end

  if (XorLanes > 0) begin : g_xor
    popcount_array #(.Lanes(XorLanes), .Width(Width), .UserWidth(UserWidth), .DspXor(1'b1),
                     .OutWidth(OutWidth)) u_xor (
      .clk_i, .en_i, .a_i(a_i[Lanes*Width-1:LutN*Width]), .b_i(b_i[Lanes*Width-1:LutN*Width]),
      .user_i, .count_o(count_o[Lanes*OutWidth-1:LutN*OutWidth]), .user_o);
  end

  if (LutN > 0) begin : g_lut
    logic [LutN*OutWidth-1:0] cnt;
    logic [UserWidth-1:0]     usr;
    popcount_array #(.Lanes(LutN), .Width(Width), .UserWidth(UserWidth), .DspXor(1'b0),
                     .OutWidth(OutWidth)) u_lut (
      .clk_i, .en_i, .a_i(a_i[LutN*Width-1:0]), .b_i(b_i[LutN*Width-1:0]),
      .user_i, .count_o(cnt), .user_o(usr));

    // Pad enabled registers: the counts at the DSP lanes' latency.
    for (genvar k = 0; k <= Pad; k++) begin : g_pad
      logic [LutN*OutWidth-1:0] c;
      logic [UserWidth-1:0]     u;
      if (k == 0) begin : g_in
        assign c = cnt;
        assign u = usr;
      end else begin : g_reg
        always_ff @(posedge clk_i) begin
          if (en_i) begin
            c <= g_pad[k-1].c;
            u <= g_pad[k-1].u;
          end
        end
      end
    end
    assign count_o[LutN*OutWidth-1:0] = g_pad[Pad].c;
    if (XorLanes == 0) begin : g_user
      assign user_o = g_pad[Pad].u;
    end else begin : g_no_user
      logic [UserWidth-1:0] u_unused;  // the DSP lanes carry the side band
      assign u_unused = g_pad[Pad].u;
    end
  end
endmodule
