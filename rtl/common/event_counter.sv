// event_counter: a wide event counter split into a low and a high part with
// a registered carry between them, so that no carry chain is longer than
// LowWidth bits (a 32-bit counter in one chain is 8 CARRY4 + 1 LUT levels).
//
// Parameters: Width — counter bits; LowWidth — bits of the low part
//             (1 .. Width-1).
// Ports:      clear_i — zero the counter (wins over inc_i); inc_i — count
//             one event; count_o — {high, low}.
// Timing:     the high part takes a carry one cycle after the low part
//             wrapped, so count_o is exact from the second cycle after the
//             last event (read it once the events have stopped).
// Reset:      rst_ni active-low synchronous, to zero.
module event_counter #(
  parameter int unsigned Width    = 32,
  parameter int unsigned LowWidth = 16
) (
  input  logic             clk_i,
  input  logic             rst_ni,
  input  logic             clear_i,
  input  logic             inc_i,
  output logic [Width-1:0] count_o
);
  logic [LowWidth-1:0]       lo_q;
  logic [Width-LowWidth-1:0] hi_q;
  logic                      carry_q;

  always_ff @(posedge clk_i) begin
    if (!rst_ni || clear_i) begin
      lo_q    <= '0;
      hi_q    <= '0;
      carry_q <= 1'b0;
    end else begin
      if (inc_i) lo_q <= lo_q + 1'b1;
      carry_q <= inc_i && lo_q == '1;
      if (carry_q) hi_q <= hi_q + 1'b1;
    end
  end

  assign count_o = {hi_q, lo_q};
endmodule
