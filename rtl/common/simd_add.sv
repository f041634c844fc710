// simd_add: Fields independent additions sum[f] = a[f] + b[f] of Width-bit
// fields, packed floor(48 / Width) to a dsp_alu48 slice. The caller keeps
// every sum below 2^Width (no carry may leave a field: it would land in the
// next one); the result is the sum modulo 2^Width per field.
//
// Parameters: Fields, Width (1..48), InReg (dsp_alu48: 1 = inputs
//             registered in the slice).
// Ports:      en_i; a_i/b_i/sum_o[f*Width +: Width].
// Latency:    1 + InReg enabled cycles.
// No reset (pure datapath).
//
// Synthesis (SYNTHESIS defined) builds the slices. Simulation uses one
// whole-vector addition with the carries cut where a slice ends (the top
// bit of a slice's last field is added by XOR, so its carry goes nowhere),
// which is the slices' result for every input, a carry from one field into
// the next one of its slice included: a few word operations per cycle
// instead of a field move per field in Verilator.
// scripts/check-primitives-equiv.sh proves the two equal.
module simd_add #(
  parameter int unsigned Fields = 16,
  parameter int unsigned Width  = 3,
  parameter bit          InReg  = 1'b0
) (
  input  logic                    clk_i,
  input  logic                    en_i,
  input  logic [Fields*Width-1:0] a_i,
  input  logic [Fields*Width-1:0] b_i,
  output logic [Fields*Width-1:0] sum_o
);
  if (Width < 1 || Width > 48 || Fields < 1) begin : g_bad_fields
    $error("simd_add: Width must be 1..48 (a field fits one DSP48E1 ALU) and Fields >= 1");
  end
  localparam int unsigned F    = 48 / Width;             // fields per slice
`ifdef SYNTHESIS
  localparam int unsigned NDsp = (Fields + F - 1) / F;
  localparam int unsigned Pad  = 48 - F * Width;          // unused top bits per slice

  // Static wiring (generate, not loops in always_comb: Verilator does not
  // unroll loops over more than 64 fields and would then simulate every
  // part-select bit by bit).
  logic [NDsp*48-1:0] opa, opb, sum;
  for (genvar k = 0; k < NDsp; k++) begin : g_slice
    for (genvar j = 0; j < F; j++) begin : g_field
      if (k * F + j < Fields) begin : g_used
        assign opa[k*48 + j*Width +: Width] = a_i[(k*F + j)*Width +: Width];
        assign opb[k*48 + j*Width +: Width] = b_i[(k*F + j)*Width +: Width];
        assign sum_o[(k*F + j)*Width +: Width] = sum[k*48 + j*Width +: Width];
      end else begin : g_empty
        assign opa[k*48 + j*Width +: Width] = '0;
        assign opb[k*48 + j*Width +: Width] = '0;
      end
    end
    if (Pad > 0) begin : g_pad
      assign opa[k*48 + F*Width +: Pad] = '0;
      assign opb[k*48 + F*Width +: Pad] = '0;
    end
    dsp_alu48 #(.InReg(InReg)) u_add (
      .clk_i, .en_i, .a_i(opa[k*48 +: 48]), .b_i(opb[k*48 +: 48]), .sum_o(sum[k*48 +: 48]));
  end

  logic [NDsp*48-1:0] sum_unused;  // padding between and after the fields
  assign sum_unused = sum;
`else
  // cut[b] = 1: bit b is the top bit of the last field of a slice
  function automatic logic [Fields*Width-1:0] slice_tops();
    logic [Fields*Width-1:0] m;
    m = '0;
    for (int unsigned f = 0; f < Fields; f++)
      if (f % F == F - 1 || f == Fields - 1) m[f*Width + Width - 1] = 1'b1;
    slice_tops = m;
  endfunction
  localparam logic [Fields*Width-1:0] Cut = slice_tops();

  logic [Fields*Width-1:0] a, b, sum_q;
  if (InReg) begin : g_in_reg
    logic [Fields*Width-1:0] a_q, b_q;
    always_ff @(posedge clk_i) begin
      if (en_i) begin
        a_q <= a_i;
        b_q <= b_i;
      end
    end
    assign a = a_q;
    assign b = b_q;
  end else begin : g_in_comb
    assign a = a_i;
    assign b = b_i;
  end
  always_ff @(posedge clk_i) begin
    if (en_i) sum_q <= ((a & ~Cut) + (b & ~Cut)) ^ ((a ^ b) & Cut);
  end
  assign sum_o = sum_q;
`endif
endmodule
