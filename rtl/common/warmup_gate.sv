// warmup_gate: the one stale-state scheme of both cores. A core's pipeline
// moves as a whole (en_i = its step enable) and its datapath registers have
// no reset, so after a reset the first Steps steps bring stale side-band
// bits (valid, last, live) to the point where the core acts on them. The
// gate masks exactly those: warm_o goes high once Steps steps have been
// taken since reset, and stays high until the next reset. Steps is the
// latency, in steps, from the first reset or written stage to the masked
// point (elas_latency_pkg), so no step of the first frame is masked: the
// core needs no busy purge after reset and no frame gets slower.
//
// Parameters: Steps (>= 1).
// Ports:      en_i — the core's step enable; warm_o — stale steps are past.
module warmup_gate #(
  parameter int unsigned Steps = 8
) (
  input  logic clk_i,
  input  logic rst_ni,
  input  logic en_i,
  output logic warm_o
);
  localparam int unsigned CntWidth = $clog2(Steps + 1);

  if (Steps < 1) begin : g_bad_steps
    $error("warmup_gate: Steps must be >= 1");
  end

  logic [CntWidth-1:0] cnt_q;
  assign warm_o = cnt_q == CntWidth'(Steps);
  always_ff @(posedge clk_i) begin
    if (!rst_ni) cnt_q <= '0;
    else if (en_i && !warm_o) cnt_q <= cnt_q + 1'b1;
  end
endmodule
