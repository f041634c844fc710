// elas_ctrl: the register block both accelerators share — the AXI4-Lite
// front end (axil_slave), the common block of the register map (ID ..
// POINTS, elas_regmap_pkg, docs/registers.md), CTRL.SOFT_RESET, the START
// queue, STATUS with its W1C event bits, the level interrupt and the frame
// counters. A top adds its own registers (offsets 0x080 and up) through the
// core register port and connects its core to the START / status / counter
// ports.
//
// Parameters: CoreId (REG_ID), MaxWidth, MaxHeight, NumDisp, Window,
//             ParamA, ParamB — the read-only synthesis parameters;
//             CntWidth — bits of CYCLES, IN_STALLS, OUT_STALLS, FRAMES
//             (16 < CntWidth <= 32; the counters wrap).
// Core register port: reg_wr_o is the write strobe of every write (with
//   reg_addr_o, reg_wdata_o) — the top decodes its own offsets and ignores
//   the rest; reg_raddr_o is the read address, reg_rdata_i the top's value
//   for it (0 for offsets it does not map), used for every offset the
//   common block does not map.
// START: a write of CTRL bit 0 is taken (start_o, one cycle) while
//   !busy_i, else queued one deep (CTRL reads 1) and taken the first cycle
//   busy_i is low. It is never taken in the cycle after a register write,
//   so a core's registered (one cycle) configuration check always describes
//   the registers it latches with start_o.
// Status: done_i and the err_*_i pulses set STATUS bits 1..6 (an event wins
//   over a simultaneous clear); busy_i is STATUS bit 0. done_i also counts
//   FRAMES. cnt_clear_i zeroes CYCLES / IN_STALLS / OUT_STALLS (a frame
//   starts); cycle_inc_i, in_stall_inc_i, out_stall_inc_i count one each.
//   points_i is read as POINTS (the core's own count).
// Reset: rst_ni active-low synchronous for everything; rst_core_no is
//   rst_ni and one cycle after a CTRL.SOFT_RESET write: it resets every
//   register here but the AXI front end, and the core.
`include "elas_assert.svh"

module elas_ctrl #(
  parameter int unsigned CoreId    = 0,
  parameter int unsigned MaxWidth  = 2048,
  parameter int unsigned MaxHeight = 2047,
  parameter int unsigned NumDisp   = 128,
  parameter int unsigned Window    = 9,
  parameter int unsigned ParamA    = 0,
  parameter int unsigned ParamB    = 0,
  parameter int unsigned CntWidth  = 32
) (
  input  logic        clk_i,
  input  logic        rst_ni,
  // AXI4-Lite
  input  logic [7:0]  s_axi_awaddr,
  input  logic        s_axi_awvalid,
  output logic        s_axi_awready,
  input  logic [31:0] s_axi_wdata,
  input  logic [3:0]  s_axi_wstrb,
  input  logic        s_axi_wvalid,
  output logic        s_axi_wready,
  output logic [1:0]  s_axi_bresp,
  output logic        s_axi_bvalid,
  input  logic        s_axi_bready,
  input  logic [7:0]  s_axi_araddr,
  input  logic        s_axi_arvalid,
  output logic        s_axi_arready,
  output logic [31:0] s_axi_rdata,
  output logic [1:0]  s_axi_rresp,
  output logic        s_axi_rvalid,
  input  logic        s_axi_rready,
  output logic        irq_o,
  // core reset (system reset or SOFT_RESET)
  output logic        rst_core_no,
  // core-specific registers
  output logic        reg_wr_o,
  output logic [7:0]  reg_addr_o,
  output logic [31:0] reg_wdata_o,
  output logic [7:0]  reg_raddr_o,
  input  logic [31:0] reg_rdata_i,
  // common frame registers
  output logic [15:0] width_o,
  output logic [15:0] height_o,
  output logic [15:0] disp_num_o,
  // frame control and status
  output logic        start_o,
  input  logic        busy_i,
  input  logic        done_i,
  input  logic        err_config_i,
  input  logic        err_short_i,
  input  logic        err_long_i,
  input  logic        err_short_grid_i,
  input  logic        err_long_grid_i,
  // counters
  input  logic        cnt_clear_i,
  input  logic        cycle_inc_i,
  input  logic        in_stall_inc_i,
  input  logic        out_stall_inc_i,
  input  logic [31:0] points_i
);
  if (CntWidth <= 16 || CntWidth > 32) begin : g_bad_cnt_width
    $error("elas_ctrl: CntWidth must be 17..32");
  end

  logic        wr, rd_unused;      // reads have no side effects
  logic [7:0]  wr_addr, rd_addr;
  logic [31:0] wr_data, rd_data;
  logic [3:0]  wr_strb_unused;     // full-word registers only

  axil_slave #(.AddrWidth(8)) u_axil (
    .clk_i, .rst_ni, .s_axi_awaddr, .s_axi_awvalid, .s_axi_awready, .s_axi_wdata, .s_axi_wstrb,
    .s_axi_wvalid, .s_axi_wready, .s_axi_bresp, .s_axi_bvalid, .s_axi_bready, .s_axi_araddr,
    .s_axi_arvalid, .s_axi_arready, .s_axi_rdata, .s_axi_rresp, .s_axi_rvalid, .s_axi_rready,
    .wr_o(wr), .wr_addr_o(wr_addr), .wr_data_o(wr_data), .wr_strb_o(wr_strb_unused),
    .rd_o(rd_unused), .rd_addr_o(rd_addr), .rd_data_i(rd_data));

  assign reg_wr_o    = wr;
  assign reg_addr_o  = wr_addr;
  assign reg_wdata_o = wr_data;
  assign reg_raddr_o = rd_addr;

  logic wr_ctrl, wr_status;
  assign wr_ctrl   = wr && wr_addr == 8'(elas_regmap_pkg::REG_CTRL);
  assign wr_status = wr && wr_addr == 8'(elas_regmap_pkg::REG_STATUS);

  // CTRL bit 1 (SOFT_RESET): one cycle of synchronous reset for everything
  // but the AXI4-Lite front end, so that a core stuck on a broken stream
  // (a DMA halted mid-frame) can be recovered without a system reset; the
  // write's own response still completes. Registers return to their reset
  // values.
  logic soft_rst_q, rst_core_n;
  always_ff @(posedge clk_i) begin
    if (!rst_ni) soft_rst_q <= 1'b0;
    else         soft_rst_q <= wr_ctrl && wr_data[1];
  end
  assign rst_core_n  = rst_ni && !soft_rst_q;
  assign rst_core_no = rst_core_n;

  // ---- START queue -------------------------------------------------------
  // The AXI front end takes at most every other cycle a write, so wr_prev_q
  // is low in the cycle of the START write itself: an idle core takes that
  // START at once, a queued one waits one cycle after a register write.
  logic start_wr, start_pending_q, wr_prev_q;
  assign start_wr = wr_ctrl && wr_data[0];
  assign start_o  = !busy_i && !wr_prev_q && (start_wr || start_pending_q);

  // ---- registers ---------------------------------------------------------
  logic [15:0] width_q, height_q, disp_num_q;
  logic [6:0]  irq_en_q;
  logic [6:1]  status_q, status_set;
  logic        irq_q;
  assign status_set = {err_long_grid_i, err_short_grid_i, err_long_i, err_short_i, err_config_i, done_i};

  always_ff @(posedge clk_i) begin
    if (!rst_core_n) begin
      start_pending_q <= 1'b0;
      wr_prev_q       <= 1'b0;
      width_q         <= '0;
      height_q        <= '0;
      disp_num_q      <= 16'(NumDisp);
      irq_en_q        <= '0;
      status_q        <= '0;
      irq_q           <= 1'b0;
    end else begin
      if (start_o) start_pending_q <= 1'b0;
      else if (start_wr) start_pending_q <= 1'b1;
      wr_prev_q <= wr;
      if (wr) begin
        case (wr_addr)
          8'(elas_regmap_pkg::REG_IRQ_EN):   irq_en_q   <= wr_data[6:0];
          8'(elas_regmap_pkg::REG_WIDTH):    width_q    <= wr_data[15:0];
          8'(elas_regmap_pkg::REG_HEIGHT):   height_q   <= wr_data[15:0];
          8'(elas_regmap_pkg::REG_DISP_NUM): disp_num_q <= wr_data[15:0];
          default: ;
        endcase
      end
      // W1C; a new event in the same cycle wins.
      status_q <= (status_q & ~(wr_status ? wr_data[6:1] : 6'd0)) | status_set;
      irq_q    <= |({status_q, busy_i} & irq_en_q);
    end
  end

  assign width_o    = width_q;
  assign height_o   = height_q;
  assign disp_num_o = disp_num_q;
  assign irq_o      = irq_q;

  // ---- counters ----------------------------------------------------------
  // Split counters (event_counter): no carry chain is longer than 16 bits.
  logic [CntWidth-1:0] cycles, in_stalls, out_stalls, frames;
  event_counter #(.Width(CntWidth)) u_cycles (
    .clk_i, .rst_ni(rst_core_n), .clear_i(cnt_clear_i), .inc_i(cycle_inc_i), .count_o(cycles));
  event_counter #(.Width(CntWidth)) u_in_stalls (
    .clk_i, .rst_ni(rst_core_n), .clear_i(cnt_clear_i), .inc_i(in_stall_inc_i), .count_o(in_stalls));
  event_counter #(.Width(CntWidth)) u_out_stalls (
    .clk_i, .rst_ni(rst_core_n), .clear_i(cnt_clear_i), .inc_i(out_stall_inc_i), .count_o(out_stalls));
  event_counter #(.Width(CntWidth)) u_frames (
    .clk_i, .rst_ni(rst_core_n), .clear_i(1'b0), .inc_i(done_i), .count_o(frames));

  // ---- read-back ---------------------------------------------------------
  always_comb begin
    case (rd_addr)
      8'(elas_regmap_pkg::REG_ID):         rd_data = 32'(CoreId);
      8'(elas_regmap_pkg::REG_VERSION):    rd_data = elas_regmap_pkg::VERSION;
      8'(elas_regmap_pkg::REG_MAX_WIDTH):  rd_data = 32'(MaxWidth);
      8'(elas_regmap_pkg::REG_MAX_HEIGHT): rd_data = 32'(MaxHeight);
      8'(elas_regmap_pkg::REG_NUM_DISP):   rd_data = 32'(NumDisp);
      8'(elas_regmap_pkg::REG_WINDOW):     rd_data = 32'(Window);
      8'(elas_regmap_pkg::REG_PARAM_A):    rd_data = 32'(ParamA);
      8'(elas_regmap_pkg::REG_PARAM_B):    rd_data = 32'(ParamB);
      8'(elas_regmap_pkg::REG_CTRL):       rd_data = 32'(start_pending_q);
      8'(elas_regmap_pkg::REG_STATUS):     rd_data = 32'({status_q, busy_i});
      8'(elas_regmap_pkg::REG_IRQ_EN):     rd_data = 32'(irq_en_q);
      8'(elas_regmap_pkg::REG_WIDTH):      rd_data = 32'(width_q);
      8'(elas_regmap_pkg::REG_HEIGHT):     rd_data = 32'(height_q);
      8'(elas_regmap_pkg::REG_DISP_NUM):   rd_data = 32'(disp_num_q);
      8'(elas_regmap_pkg::REG_CYCLES):     rd_data = 32'(cycles);
      8'(elas_regmap_pkg::REG_IN_STALLS):  rd_data = 32'(in_stalls);
      8'(elas_regmap_pkg::REG_OUT_STALLS): rd_data = 32'(out_stalls);
      8'(elas_regmap_pkg::REG_FRAMES):     rd_data = 32'(frames);
      8'(elas_regmap_pkg::REG_POINTS):     rd_data = points_i;
      default:                             rd_data = reg_rdata_i;
    endcase
  end

  // A START is taken only by an idle core, and a START written is never
  // lost: taken at once or queued.
  `ELAS_ASSERT(a_start_idle, start_o |-> !busy_i, clk_i, rst_core_n)
  `ELAS_ASSERT(a_start_queued, start_wr && !start_o |=> start_pending_q, clk_i, rst_core_n)
  `ELAS_ASSERT(a_start_pending_taken, start_pending_q && !busy_i && !wr_prev_q |-> start_o, clk_i, rst_core_n)
  // STATUS bits set by an event read 1 in the next cycle, whatever was cleared.
  `ELAS_ASSERT(a_status_set, |status_set |=> (status_q & $past(status_set)) == $past(status_set), clk_i,
               rst_core_n)
  // Without a STATUS write no bit clears; a W1C write clears the bits
  // written with 1 unless an event sets them in the same cycle.
  `ELAS_ASSERT(a_status_hold, !wr_status |=> (status_q & $past(status_q)) == $past(status_q), clk_i, rst_core_n)
  `ELAS_ASSERT(a_status_w1c, wr_status |=> (status_q & $past(wr_data[6:1]) & ~$past(status_set)) == 6'd0,
               clk_i, rst_core_n)
endmodule
