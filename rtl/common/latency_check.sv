// latency_check: simulation-only proof that a block's side band (user_i ->
// user_o, info_i -> info_o) comes out exactly Latency enabled cycles after
// it went in, Latency being the block's elas_latency_pkg function. A block
// instantiates it on its own side band, so a changed pipeline that is not
// reflected in the package fails the first test that runs the block. Empty
// for synthesis (SYNTHESIS defined).
//
// Parameters: Width (side band bits), Latency (>= 1, enabled cycles).
// Ports:      en_i — the block's enable; in_i / out_i — its side band.
`include "elas_assert.svh"

module latency_check #(
  parameter int unsigned Width   = 1,
  parameter int unsigned Latency = 1
) (
  input  logic             clk_i,
  input  logic             en_i,
  input  logic [Width-1:0] in_i,
  input  logic [Width-1:0] out_i
);
`ifndef SYNTHESIS
  // Latency 0 (a block whose own check rejects its parameters) checks nothing.
  if (Latency > 0) begin : g_check
    int unsigned steps_q = 0;   // enabled cycles since time 0 (the block has no reset)
    always_ff @(posedge clk_i) begin
      if (en_i && steps_q < Latency) steps_q <= steps_q + 1;
    end
    for (genvar k = 0; k < Latency; k++) begin : g_pipe
      logic [Width-1:0] q;
      always_ff @(posedge clk_i) begin
        if (en_i) q <= (k == 0) ? in_i : g_pipe[(k == 0) ? 0 : k - 1].q;
      end
    end
    logic [Width-1:0] want;
    assign want = g_pipe[Latency-1].q;
    `ELAS_ASSERT(a_latency, steps_q >= Latency |-> out_i == want, clk_i, 1'b1)
  end
`else
  logic unused;
  assign unused = ^{clk_i, en_i, in_i, out_i};
`endif
endmodule
