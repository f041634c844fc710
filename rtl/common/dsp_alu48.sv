// dsp_alu48: registered 48-bit operation of one DSP48E1 slice's ALU (no
// multiplier): Xor = 0: sum_o = a_i + b_i (mod 2^48), used as a SIMD adder —
// callers pack several independent fields with enough headroom that no
// carry crosses a field boundary (simd_add); Xor = 1: sum_o = a_i ^ b_i, the
// logic unit. X = A:B, Y = C, Z = 0 (OPMODE 000_11_11, ALUMODE 0000) for
// the sum; X = A:B, Y = 0, Z = C (OPMODE 011_00_11, ALUMODE 0100) for the
// XOR. Only the P register is used, or also the A, B and C input registers
// with InReg = 1.
//
// Parameters: InReg — 1: inputs registered inside the slice (latency 2),
//             0: inputs straight into the ALU (latency 1);
//             Xor — 0: add, 1: bitwise XOR.
// Ports:      en_i — clock enable of every register used; a_i, b_i; sum_o.
// Synthesis (SYNTHESIS defined, Yosys and Vivado) instantiates DSP48E1;
// simulation uses the behavioural model below, which
// scripts/check-primitives-equiv.sh proves equivalent to the vendor cell model.
// No reset (pure datapath).
module dsp_alu48 #(
  parameter bit InReg = 1'b0,
  parameter bit Xor   = 1'b0
) (
  input  logic        clk_i,
  input  logic        en_i,
  input  logic [47:0] a_i,
  input  logic [47:0] b_i,
  output logic [47:0] sum_o
);
`ifdef SYNTHESIS
  localparam integer IR = InReg ? 1 : 0;
  DSP48E1 #(
    .A_INPUT("DIRECT"), .B_INPUT("DIRECT"), .USE_DPORT("FALSE"), .USE_MULT("NONE"),
    .USE_SIMD("ONE48"), .USE_PATTERN_DETECT("NO_PATDET"), .AUTORESET_PATDET("NO_RESET"),
    .AREG(IR), .ACASCREG(IR), .BREG(IR), .BCASCREG(IR), .CREG(IR), .DREG(0), .ADREG(0),
    .MREG(0), .PREG(1), .INMODEREG(0), .OPMODEREG(0), .ALUMODEREG(0), .CARRYINREG(0),
    .CARRYINSELREG(0)
  ) u_dsp (
    .CLK(clk_i),
    .A(a_i[47:18]), .B(a_i[17:0]), .C(b_i), .D(25'd0),
    .OPMODE(Xor ? 7'b0110011 : 7'b0001111), .ALUMODE(Xor ? 4'b0100 : 4'b0000), .INMODE(5'b00000),
    .CARRYINSEL(3'b000), .CARRYIN(1'b0),
    .CEA1(1'b0), .CEA2(en_i), .CEB1(1'b0), .CEB2(en_i), .CEC(en_i), .CEP(en_i),
    .CEAD(1'b0), .CED(1'b0), .CEM(1'b0), .CEALUMODE(1'b0), .CECTRL(1'b0),
    .CECARRYIN(1'b0), .CEINMODE(1'b0),
    .RSTA(1'b0), .RSTB(1'b0), .RSTC(1'b0), .RSTD(1'b0), .RSTM(1'b0), .RSTP(1'b0),
    .RSTALLCARRYIN(1'b0), .RSTALUMODE(1'b0), .RSTCTRL(1'b0), .RSTINMODE(1'b0),
    .ACIN(30'd0), .BCIN(18'd0), .PCIN(48'd0), .CARRYCASCIN(1'b0), .MULTSIGNIN(1'b0),
    .P(sum_o),
    .ACOUT(), .BCOUT(), .PCOUT(), .CARRYOUT(), .CARRYCASCOUT(), .MULTSIGNOUT(),
    .OVERFLOW(), .UNDERFLOW(), .PATTERNDETECT(), .PATTERNBDETECT()
  );
`else
  logic [47:0] a_q, b_q, p_q;
  if (InReg) begin : g_in_reg
    always_ff @(posedge clk_i) begin
      if (en_i) begin
        a_q <= a_i;
        b_q <= b_i;
      end
    end
  end else begin : g_in_comb
    assign a_q = a_i;
    assign b_q = b_i;
  end
  always_ff @(posedge clk_i) begin
    if (en_i) p_q <= Xor ? a_q ^ b_q : a_q + b_q;
  end
  assign sum_o = p_q;
`endif
endmodule
