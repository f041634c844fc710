// xor_full_adder: the full adder of three XOR pairs, {c_o, s_o} =
// (a_i[0]^b_i[0]) + (a_i[1]^b_i[1]) + (a_i[2]^b_i[2]) — the first level of
// a Hamming-distance popcount. Each output is a 6-input function, so it is
// exactly one LUT6; in synthesis the two LUT6 are instantiated, because
// ABC, on a whole flattened accelerator, often splits the XORs into
// separate LUT2s (measured: about 3,000 extra LUTs per 128-lane array).
// Simulation uses the behavioural expressions below, which
// scripts/check-primitives-equiv.sh proves equal to the instances.
//
// Ports: a_i, b_i (3 bits each; constant zeros for a short last triple).
module xor_full_adder (
  input  logic [2:0] a_i,
  input  logic [2:0] b_i,
  output logic       s_o,
  output logic       c_o
);
`ifdef SYNTHESIS
  // LUT inputs I0..I5 = a0, b0, a1, b1, a2, b2: INIT[k] is the output for
  // k = {b2, a2, b1, a1, b0, a0}.
  LUT6 #(.INIT(64'h6996966996696996)) u_sum (   // parity of the six
    .O(s_o), .I0(a_i[0]), .I1(b_i[0]), .I2(a_i[1]), .I3(b_i[1]), .I4(a_i[2]), .I5(b_i[2]));
  LUT6 #(.INIT(64'h06606ff66ff60660)) u_carry ( // majority of the three XORs
    .O(c_o), .I0(a_i[0]), .I1(b_i[0]), .I2(a_i[1]), .I3(b_i[1]), .I4(a_i[2]), .I5(b_i[2]));
`else
  logic [2:0] x;
  assign x   = a_i ^ b_i;
  assign s_o = ^x;
  assign c_o = (x[0] & x[1]) | (x[0] & x[2]) | (x[1] & x[2]);
`endif
endmodule
