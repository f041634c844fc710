// census: census descriptor of the centre pixel of a Window x Window patch
// (SPEC §3): offsets enumerated row offset outer, column offset inner, the
// centre skipped; bit k = 1 iff the k-th neighbour is brighter than the centre.
//
// Parameters: Window — odd window size (3..13); PixWidth — bits per pixel.
// Ports:      win_i  — row-major patch as produced by window_regs
//                      (pixel (i, j) at [(i*Window + j)*PixWidth +: PixWidth]);
//             desc_o — registered descriptor, Window*Window-1 bits, bit k of
//                      the SPEC order at index k.
// Latency:    1 enabled cycle. No reset (pure datapath).
module census #(
  parameter int unsigned Window   = 9,
  parameter int unsigned PixWidth = 8,
  parameter int unsigned Bits     = Window * Window - 1
) (
  input  logic                                clk_i,
  input  logic                                en_i,
  input  logic [Window*Window*PixWidth-1:0]   win_i,
  output logic [Bits-1:0]                     desc_o
);
  localparam int unsigned Centre = (Window * Window) / 2;

  logic [Bits-1:0]     desc_d;
  logic [PixWidth-1:0] centre;

  assign centre = win_i[Centre*PixWidth +: PixWidth];

  always_comb begin
    for (int p = 0; p < Centre; p++)
      desc_d[p] = win_i[p*PixWidth +: PixWidth] > centre;
    for (int p = Centre + 1; p < Window * Window; p++)
      desc_d[p-1] = win_i[p*PixWidth +: PixWidth] > centre;
  end

  always_ff @(posedge clk_i) begin
    if (en_i) desc_o <= desc_d;
  end
endmodule
