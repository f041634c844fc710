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
  localparam int unsigned F    = 48 / Width;             // fields per slice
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
endmodule
