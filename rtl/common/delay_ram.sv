// delay_ram: a run-time variable delay line in one block RAM (ring of
// Depth words, write pointer advancing with en_i, registered read).
//
// Parameters: Width — bits per entry; Depth — ring size, power of two.
// Ports:      en_i    — advance one step (writes data_i, reads, moves on);
//             delay_i — read offset k (1 .. Depth-1): data_o during step u
//                       is data_i of step u-1-k (total delay k+1 steps);
//             data_o  — registered read port.
// Used for the dense prior (delayed rd rows + rd columns to the census
// centre) and for the left results that meet lr_check's finished right
// results (dense and support cores).
// No reset (pure datapath; the first Depth outputs after reset are stale).
`include "elas_assert.svh"

module delay_ram #(
  parameter int unsigned Width     = 9,
  parameter int unsigned Depth     = 8192,
  parameter int unsigned AddrWidth = $clog2(Depth)
) (
  input  logic                 clk_i,
  input  logic                 en_i,
  input  logic [AddrWidth-1:0] delay_i,
  input  logic [Width-1:0]     data_i,
  output logic [Width-1:0]     data_o
);
  logic [Width-1:0]     mem [0:Depth-1];
  logic [AddrWidth-1:0] wptr_q;  // any start value: only differences matter
  logic [Width-1:0]     rd_q;

  always_ff @(posedge clk_i) begin
    if (en_i) begin
      mem[wptr_q] <= data_i;
      rd_q        <= mem[wptr_q - delay_i];
      wptr_q      <= wptr_q + 1'b1;
    end
  end

  assign data_o = rd_q;

  // The ring wraps through AddrWidth bits: Depth must be 2^AddrWidth.
  `ELAS_ASSERT_INIT(a_depth_pow2, Depth == (1 << AddrWidth))
endmodule
