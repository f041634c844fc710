// elas_support: the support accelerator (SPEC F1-F4, §10) — support_core
// behind the AXI4-Lite register map of elas_regmap_pkg (docs/registers.md):
// the common block (elas_ctrl: ID .. POINTS, START queue, STATUS, the level
// interrupt irq_o = |(STATUS & IRQ_EN), the frame counters) and the support
// block (0x080 ..) here. Frame-buffer pixels in (s_axis_pix, byte 0 = L,
// byte 1 = R), support records out (m_axis_sup, trailer with TLAST).
//
// Parameters: MaxWidth (power of two), MaxHeight, NumDisp (D, 16..256),
//             SupportWindow (odd, 5..13), InconWin (q >= 1),
//             RedunDistMax (>= 1).
`include "elas_assert.svh"

module elas_support #(
  parameter int unsigned MaxWidth      = 2048,
  parameter int unsigned MaxHeight     = 2047,
  parameter int unsigned NumDisp       = 128,
  parameter int unsigned SupportWindow = 9,
  parameter int unsigned InconWin      = 4,
  parameter int unsigned RedunDistMax  = 8
) (
  input  logic        clk_i,
  input  logic        rst_ni,
  // pixels
  input  logic [31:0] s_axis_pix_tdata,
  input  logic        s_axis_pix_tvalid,
  output logic        s_axis_pix_tready,
  input  logic        s_axis_pix_tlast,
  // records
  output logic [31:0] m_axis_sup_tdata,
  output logic        m_axis_sup_tvalid,
  input  logic        m_axis_sup_tready,
  output logic        m_axis_sup_tlast,
  // control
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
  output logic        irq_o
);
  localparam int unsigned Rs   = (SupportWindow - 1) / 2;
  localparam int unsigned YOff = 32;   // support_core's row offset: > Rs + InconWin + 1

  // Elaboration-time parameter checks: a generate-scope $error stops the
  // simulator and Yosys alike (ctest rtl.param_checks tries each).
  if (SupportWindow % 2 != 1 || SupportWindow < 5 || SupportWindow > 13) begin : g_bad_support_window
    $error("elas_support: SupportWindow must be odd, 5..13");
  end
  if (MaxWidth < 16 || MaxWidth > 4096 || (MaxWidth & (MaxWidth - 1)) != 0) begin : g_bad_max_width
    $error("elas_support: MaxWidth must be a power of two, 16..4096");
  end
  if (NumDisp < 16 || NumDisp > 256) begin : g_bad_num_disp
    $error("elas_support: NumDisp must be 16..256");
  end
  if (InconWin < 1 || Rs + InconWin + 1 >= YOff) begin : g_bad_incon_win
    $error("elas_support: InconWin must be 1..30 - (SupportWindow - 1) / 2");
  end

  // =====================================================================
  // Register block: the common part (elas_ctrl) and the support registers
  // =====================================================================
  logic        rst_core_n, start, busy, done, err_config, err_short, err_long;
  logic        cnt_clear, cycle_inc, in_stall_inc, out_stall_inc;
  logic [23:0] points;
  logic [15:0] width, height, disp_num;
  logic        wr;
  logic [7:0]  wr_addr, rd_addr;
  logic [31:0] wr_data, rd_data;

  elas_ctrl #(.CoreId(elas_regmap_pkg::ID_SUPPORT), .MaxWidth(MaxWidth), .MaxHeight(MaxHeight),
              .NumDisp(NumDisp), .Window(SupportWindow), .ParamA(InconWin), .ParamB(RedunDistMax)) u_ctrl (
    .clk_i, .rst_ni, .s_axi_awaddr, .s_axi_awvalid, .s_axi_awready, .s_axi_wdata, .s_axi_wstrb,
    .s_axi_wvalid, .s_axi_wready, .s_axi_bresp, .s_axi_bvalid, .s_axi_bready, .s_axi_araddr,
    .s_axi_arvalid, .s_axi_arready, .s_axi_rdata, .s_axi_rresp, .s_axi_rvalid, .s_axi_rready, .irq_o,
    .rst_core_no(rst_core_n), .reg_wr_o(wr), .reg_addr_o(wr_addr), .reg_wdata_o(wr_data),
    .reg_raddr_o(rd_addr), .reg_rdata_i(rd_data),
    .width_o(width), .height_o(height), .disp_num_o(disp_num),
    .start_o(start), .busy_i(busy), .done_i(done), .err_config_i(err_config), .err_short_i(err_short),
    .err_long_i(err_long), .err_short_grid_i(1'b0), .err_long_grid_i(1'b0),   // no grid stream
    .cnt_clear_i(cnt_clear), .cycle_inc_i(cycle_inc), .in_stall_inc_i(in_stall_inc),
    .out_stall_inc_i(out_stall_inc), .points_i(32'(points)));

  logic [15:0] min_cand_q;
  logic [1:0]  m2_excl_q;
  logic [7:0]  ratio_q, incon_thresh_q, min_support_q, redun_thresh_q;
  logic [7:0]  redun_dist_q;
  logic        lr_en_q;
  logic [7:0]  lr_thresh_q;

  always_ff @(posedge clk_i) begin
    if (!rst_core_n) begin
      min_cand_q     <= 16'd10;
      m2_excl_q      <= 2'd1;
      ratio_q        <= 8'd205;
      incon_thresh_q <= 8'd1;
      min_support_q  <= 8'd12;
      redun_dist_q   <= 8'd0;
      redun_thresh_q <= 8'd0;
      lr_en_q        <= 1'b1;
      lr_thresh_q    <= 8'd1;
    end else if (wr) begin
      case (wr_addr)
        8'(elas_regmap_pkg::REG_MIN_CANDIDATES):    min_cand_q <= wr_data[15:0];
        8'(elas_regmap_pkg::REG_M2_EXCL):           m2_excl_q <= (wr_data[31:2] != 0) ? 2'd3 : wr_data[1:0];
        8'(elas_regmap_pkg::REG_RATIO):             ratio_q <= wr_data[7:0];
        8'(elas_regmap_pkg::REG_INCON_THRESH):      incon_thresh_q <= wr_data[7:0];
        8'(elas_regmap_pkg::REG_MIN_SUPPORT):       min_support_q <= wr_data[7:0];
        8'(elas_regmap_pkg::REG_REDUN_DIST):        redun_dist_q <= (wr_data[31:8] != 0) ? 8'hFF : wr_data[7:0];
        8'(elas_regmap_pkg::REG_REDUN_THRESH):      redun_thresh_q <= wr_data[7:0];
        8'(elas_regmap_pkg::REG_SUPPORT_LR_EN):     lr_en_q <= wr_data[0];
        8'(elas_regmap_pkg::REG_SUPPORT_LR_THRESH): lr_thresh_q <= wr_data[7:0];
        default: ;
      endcase
    end
  end

  always_comb begin
    case (rd_addr)
      8'(elas_regmap_pkg::REG_MIN_CANDIDATES):    rd_data = 32'(min_cand_q);
      8'(elas_regmap_pkg::REG_M2_EXCL):           rd_data = 32'(m2_excl_q);
      8'(elas_regmap_pkg::REG_RATIO):             rd_data = 32'(ratio_q);
      8'(elas_regmap_pkg::REG_INCON_THRESH):      rd_data = 32'(incon_thresh_q);
      8'(elas_regmap_pkg::REG_MIN_SUPPORT):       rd_data = 32'(min_support_q);
      8'(elas_regmap_pkg::REG_REDUN_DIST):        rd_data = 32'(redun_dist_q);
      8'(elas_regmap_pkg::REG_REDUN_THRESH):      rd_data = 32'(redun_thresh_q);
      8'(elas_regmap_pkg::REG_SUPPORT_LR_EN):     rd_data = 32'(lr_en_q);
      8'(elas_regmap_pkg::REG_SUPPORT_LR_THRESH): rd_data = 32'(lr_thresh_q);
      default:                                    rd_data = '0;
    endcase
  end

  // =====================================================================
  // Core
  // =====================================================================
  support_core #(.MaxWidth(MaxWidth), .MaxHeight(MaxHeight), .NumDisp(NumDisp),
                 .SupportWindow(SupportWindow), .InconWin(InconWin), .RedunDistMax(RedunDistMax)) u_core (
    .clk_i, .rst_ni(rst_core_n),
    .start_i(start), .width_i(width), .height_i(height), .disp_num_i(disp_num), .min_cand_i(min_cand_q),
    .m2_excl_i(m2_excl_q), .ratio_i(ratio_q), .incon_thresh_i(incon_thresh_q), .min_support_i(min_support_q),
    .redun_dist_i(redun_dist_q), .redun_thresh_i(redun_thresh_q), .lr_en_i(lr_en_q), .lr_thresh_i(lr_thresh_q),
    .s_axis_pix_tdata, .s_axis_pix_tvalid, .s_axis_pix_tready, .s_axis_pix_tlast,
    .m_axis_sup_tdata, .m_axis_sup_tvalid, .m_axis_sup_tready, .m_axis_sup_tlast,
    .busy_o(busy), .done_o(done), .err_config_o(err_config), .err_short_o(err_short), .err_long_o(err_long),
    .cnt_clear_o(cnt_clear), .cycle_inc_o(cycle_inc), .in_stall_inc_o(in_stall_inc),
    .out_stall_inc_o(out_stall_inc), .points_o(points));

  // AXI4-Stream rules at the ports: the output is the core's promise, the
  // input the DMA's. A core reset (rst_ni or CTRL.SOFT_RESET) ends every
  // transfer, so both checks pause while it lasts; the input's also while
  // the core is idle, because the driver's recovery resets a DMA that may
  // still present a beat (docs/driver.md) and an idle core uses none.
  `ELAS_ASSERT_AXIS(a_pix_in, s_axis_pix_tvalid, s_axis_pix_tready, {s_axis_pix_tlast, s_axis_pix_tdata}, clk_i,
                    rst_core_n && busy)
  `ELAS_ASSERT_AXIS(a_sup_out, m_axis_sup_tvalid, m_axis_sup_tready, {m_axis_sup_tlast, m_axis_sup_tdata}, clk_i,
                    rst_core_n)
endmodule
