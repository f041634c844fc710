// elas_support: the support accelerator (SPEC F1-F4, §10). Frame-buffer
// pixels in (s_axis_pix, byte 0 = L, byte 1 = R), support records out
// (m_axis_sup, trailer with TLAST), AXI4-Lite registers (elas_regmap_pkg,
// docs/registers.md), level interrupt irq_o = |(STATUS & IRQ_EN).
//
// One raster position per clock through one pipeline that advances as a
// whole (adv): head counter -> census of L and R (line_buffer, window_regs,
// census) -> support_matcher -> consistency_window -> redundancy_check ->
// record_packer -> output skid buffer. Every position carries its
// coordinates and a "live" bit (the head is live up to the position that
// completes the last centre), so the frame ends when the packer sees the
// centre (W-1, H-1), rows past the image are generated internally (flush),
// and positions left in the pipeline are dead. After reset the pipeline is
// purged with dead positions (PurgeSteps cycles) before the first START.
//
// Parameters: MaxWidth (power of two), MaxHeight, NumDisp (D, 16..256),
//             SupportWindow (odd, 5..13), InconWin (q >= 1),
//             RedunDistMax (>= 1).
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
  localparam int unsigned Rs     = (SupportWindow - 1) / 2;
  localparam int unsigned Q      = InconWin;
  localparam int unsigned Bits   = SupportWindow * SupportWindow - 1;
  localparam int unsigned XW     = 12;
  localparam int unsigned YW     = 13;
  localparam int unsigned YOff   = 32;            // > Rs + Q + 1
  localparam int unsigned AW     = $clog2(MaxWidth);
  localparam int unsigned DistW  = $clog2(RedunDistMax + 1);
  localparam int unsigned PurgeSteps = 64 + NumDisp;  // > pipeline depth (D + 19 for Ws 9)
  localparam int unsigned PurgeW = $clog2(PurgeSteps);
  localparam int unsigned LiveX  = Q + Rs - 1;    // head x of the last centre
  localparam int unsigned WMin   = (SupportWindow > Q + Rs) ? SupportWindow : Q + Rs;
  localparam int unsigned WMax   = (MaxWidth > 4095) ? 4095 : MaxWidth;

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
  // Registers
  // =====================================================================
  logic        wr, rd_unused;   // reads have no side effects
  logic [7:0]  wr_addr, rd_addr;
  logic [31:0] wr_data, rd_data;
  logic [3:0]  wr_strb_unused;

  axil_slave #(.AddrWidth(8)) u_axil (
    .clk_i, .rst_ni, .s_axi_awaddr, .s_axi_awvalid, .s_axi_awready, .s_axi_wdata, .s_axi_wstrb,
    .s_axi_wvalid, .s_axi_wready, .s_axi_bresp, .s_axi_bvalid, .s_axi_bready, .s_axi_araddr,
    .s_axi_arvalid, .s_axi_arready, .s_axi_rdata, .s_axi_rresp, .s_axi_rvalid, .s_axi_rready,
    .wr_o(wr), .wr_addr_o(wr_addr), .wr_data_o(wr_data), .wr_strb_o(wr_strb_unused),
    .rd_o(rd_unused), .rd_addr_o(rd_addr), .rd_data_i(rd_data));

  // CTRL bit 1 (SOFT_RESET): one cycle of synchronous reset for everything
  // but the AXI4-Lite front end, so that a core stuck on a broken stream
  // (a DMA halted mid-frame) can be recovered without a system reset; the
  // write's own response still completes. Registers return to their reset
  // values.
  logic soft_rst_q, rst_core_n;
  always_ff @(posedge clk_i) begin
    if (!rst_ni) soft_rst_q <= 1'b0;
    else         soft_rst_q <= wr && 32'(wr_addr) == elas_regmap_pkg::REG_CTRL && wr_data[1];
  end
  assign rst_core_n = rst_ni && !soft_rst_q;

  logic [15:0] width_q, height_q, disp_num_q, min_cand_q;
  logic [1:0]  m2_excl_q;
  logic [7:0]  ratio_q, incon_thresh_q, min_support_q, redun_thresh_q;
  logic [7:0]  redun_dist_q;
  logic        lr_en_q;
  logic [7:0]  lr_thresh_q;
  logic [6:0]  irq_en_q;
  logic [6:1]  status_q;           // DONE, ERR_CONFIG, ERR_SHORT, ERR_LONG (+ 2 unused)
  logic        start_req_q;
  // 28-bit counters: a wider increment would be the longest carry chain
  // (> 8 levels); 2^28 cycles is 64 frames of 2048 x 2047.
  localparam int unsigned CntW = 28;
  logic [CntW-1:0] cycles_q, in_stalls_q, out_stalls_q, frames_q;
  logic [23:0] points;
  logic        busy;

  // Status events from the datapath (one-cycle pulses).
  logic ev_done, ev_config, ev_short, ev_long, start_take;

  always_ff @(posedge clk_i) begin
    if (!rst_core_n) begin
      width_q        <= '0;
      height_q       <= '0;
      disp_num_q     <= 16'(NumDisp);
      min_cand_q     <= 16'd10;
      m2_excl_q      <= 2'd1;
      ratio_q        <= 8'd205;
      incon_thresh_q <= 8'd1;
      min_support_q  <= 8'd12;
      redun_dist_q   <= 8'd0;
      redun_thresh_q <= 8'd0;
      lr_en_q        <= 1'b1;
      lr_thresh_q    <= 8'd1;
      irq_en_q       <= '0;
      status_q       <= '0;
      start_req_q    <= 1'b0;
    end else begin
      if (wr) begin
        case (32'(wr_addr))
          elas_regmap_pkg::REG_CTRL:           if (wr_data[0]) start_req_q <= 1'b1;
          elas_regmap_pkg::REG_IRQ_EN:         irq_en_q <= wr_data[6:0];
          elas_regmap_pkg::REG_WIDTH:          width_q <= wr_data[15:0];
          elas_regmap_pkg::REG_HEIGHT:         height_q <= wr_data[15:0];
          elas_regmap_pkg::REG_DISP_NUM:       disp_num_q <= wr_data[15:0];
          elas_regmap_pkg::REG_MIN_CANDIDATES: min_cand_q <= wr_data[15:0];
          elas_regmap_pkg::REG_M2_EXCL:        m2_excl_q <= (wr_data[31:2] != 0) ? 2'd3 : wr_data[1:0];
          elas_regmap_pkg::REG_RATIO:          ratio_q <= wr_data[7:0];
          elas_regmap_pkg::REG_INCON_THRESH:   incon_thresh_q <= wr_data[7:0];
          elas_regmap_pkg::REG_MIN_SUPPORT:    min_support_q <= wr_data[7:0];
          elas_regmap_pkg::REG_REDUN_DIST:     redun_dist_q <= (wr_data[31:8] != 0) ? 8'hFF : wr_data[7:0];
          elas_regmap_pkg::REG_REDUN_THRESH:   redun_thresh_q <= wr_data[7:0];
          elas_regmap_pkg::REG_SUPPORT_LR_EN:     lr_en_q <= wr_data[0];
          elas_regmap_pkg::REG_SUPPORT_LR_THRESH: lr_thresh_q <= wr_data[7:0];
          default: ;
        endcase
      end
      if (start_take) start_req_q <= 1'b0;
      // W1C, set events win over a simultaneous clear
      if (wr && 32'(wr_addr) == elas_regmap_pkg::REG_STATUS) status_q <= status_q & ~wr_data[6:1];
      if (ev_done)   status_q[1] <= 1'b1;
      if (ev_config) status_q[2] <= 1'b1;
      if (ev_short)  status_q[3] <= 1'b1;
      if (ev_long)   status_q[4] <= 1'b1;
      status_q[6:5] <= 2'b00;   // grid errors: dense core only
    end
  end

  always_comb begin
    rd_data = '0;
    case (32'(rd_addr))
      elas_regmap_pkg::REG_ID:             rd_data = elas_regmap_pkg::ID_SUPPORT;
      elas_regmap_pkg::REG_VERSION:        rd_data = elas_regmap_pkg::VERSION;
      elas_regmap_pkg::REG_MAX_WIDTH:      rd_data = 32'(MaxWidth);
      elas_regmap_pkg::REG_MAX_HEIGHT:     rd_data = 32'(MaxHeight);
      elas_regmap_pkg::REG_NUM_DISP:       rd_data = 32'(NumDisp);
      elas_regmap_pkg::REG_WINDOW:         rd_data = 32'(SupportWindow);
      elas_regmap_pkg::REG_PARAM_A:        rd_data = 32'(InconWin);
      elas_regmap_pkg::REG_PARAM_B:        rd_data = 32'(RedunDistMax);
      elas_regmap_pkg::REG_CTRL:           rd_data = 32'(start_req_q);
      elas_regmap_pkg::REG_STATUS:         rd_data = {25'b0, status_q, busy};
      elas_regmap_pkg::REG_IRQ_EN:         rd_data = 32'(irq_en_q);
      elas_regmap_pkg::REG_WIDTH:          rd_data = 32'(width_q);
      elas_regmap_pkg::REG_HEIGHT:         rd_data = 32'(height_q);
      elas_regmap_pkg::REG_DISP_NUM:       rd_data = 32'(disp_num_q);
      elas_regmap_pkg::REG_CYCLES:         rd_data = 32'(cycles_q);
      elas_regmap_pkg::REG_IN_STALLS:      rd_data = 32'(in_stalls_q);
      elas_regmap_pkg::REG_OUT_STALLS:     rd_data = 32'(out_stalls_q);
      elas_regmap_pkg::REG_FRAMES:         rd_data = 32'(frames_q);
      elas_regmap_pkg::REG_POINTS:         rd_data = 32'(points);
      elas_regmap_pkg::REG_MIN_CANDIDATES: rd_data = 32'(min_cand_q);
      elas_regmap_pkg::REG_M2_EXCL:        rd_data = 32'(m2_excl_q);
      elas_regmap_pkg::REG_RATIO:          rd_data = 32'(ratio_q);
      elas_regmap_pkg::REG_INCON_THRESH:   rd_data = 32'(incon_thresh_q);
      elas_regmap_pkg::REG_MIN_SUPPORT:    rd_data = 32'(min_support_q);
      elas_regmap_pkg::REG_REDUN_DIST:     rd_data = 32'(redun_dist_q);
      elas_regmap_pkg::REG_REDUN_THRESH:   rd_data = 32'(redun_thresh_q);
      elas_regmap_pkg::REG_SUPPORT_LR_EN:     rd_data = 32'(lr_en_q);
      elas_regmap_pkg::REG_SUPPORT_LR_THRESH: rd_data = 32'(lr_thresh_q);
      default: ;
    endcase
  end

  logic [6:0] status_all;
  assign status_all = {status_q, busy};
  always_ff @(posedge clk_i) begin
    if (!rst_core_n) irq_o <= 1'b0;
    else         irq_o <= |(status_all & irq_en_q);
  end

  // =====================================================================
  // Control
  // =====================================================================
  typedef enum logic [1:0] {S_PURGE, S_IDLE, S_RUN} state_e;
  state_e state_q;
  logic [PurgeW-1:0] purge_q;

  // Configuration check (SPEC §10), registered off the START path. A START
  // is not taken in the cycle after a register write, so the check always
  // describes the values that the frame latches.
  logic cfg_ok, cfg_ok_q, wr_prev_q;
  assign cfg_ok = cfg_ok_q;
  always_ff @(posedge clk_i) begin
    if (!rst_core_n) begin
      cfg_ok_q  <= 1'b0;
      wr_prev_q <= 1'b0;
    end else begin
      cfg_ok_q  <= width_q >= 16'(WMin) && width_q <= 16'(WMax) &&
                   height_q >= 16'(SupportWindow) && height_q <= 16'(MaxHeight) &&
                   disp_num_q >= 16'd16 && disp_num_q <= 16'(NumDisp) &&
                   min_cand_q >= 16'd2 && min_cand_q <= 16'(NumDisp) &&
                   m2_excl_q <= 2'd2 && 16'(redun_dist_q) <= 16'(RedunDistMax);
      wr_prev_q <= wr;
    end
  end

  // Frame configuration, latched at START (derived values precomputed).
  logic [XW-1:0]    f_w, f_wm1, f_w_rs, f_h, f_xint_max, f_xgrow, f_xcand;
  logic [YW-1:0]    f_hlast, f_live_y, f_yint_max;
  logic             f_dn_ok;
  logic [1:0]       f_excl;
  logic [7:0]       f_ratio, f_ithr, f_minsup, f_rthr, f_lr_thr;
  logic             f_lr_en;
  logic [DistW-1:0] f_rdist;

  logic        packer_busy, packer_done;
  logic        out_ready;
  logic        adv;

  assign start_take = start_req_q && state_q == S_IDLE && !packer_busy && !wr_prev_q;
  assign busy       = state_q != S_IDLE || packer_busy;   // also while purging after reset

  always_ff @(posedge clk_i) begin
    if (!rst_core_n) begin
      state_q <= S_PURGE;
      purge_q <= '0;
    end else begin
      case (state_q)
        S_PURGE: begin
          purge_q <= purge_q + 1;
          if (purge_q == PurgeW'(PurgeSteps - 1)) state_q <= S_IDLE;
        end
        S_IDLE: if (start_take && cfg_ok) state_q <= S_RUN;
        S_RUN:  if (packer_done) state_q <= S_IDLE;
        default: state_q <= S_IDLE;
      endcase
    end
  end

  always_ff @(posedge clk_i) begin
    if (start_take) begin
      f_w        <= XW'(width_q);
      f_wm1      <= XW'(width_q - 16'd1);
      f_w_rs     <= XW'(width_q - 16'(Rs));
      f_h        <= XW'(height_q);
      f_xint_max <= XW'(width_q - 16'd1 - 16'(Rs));
      f_xgrow    <= XW'(16'(Rs) + disp_num_q);
      f_xcand    <= XW'(16'(Rs) + min_cand_q - 16'd1);
      f_hlast    <= YW'(16'(YOff) + height_q - 16'd1);
      f_live_y   <= YW'(16'(YOff) + height_q + 16'(Q + Rs));
      f_yint_max <= YW'(16'(YOff) + height_q - 16'd1 - 16'(Rs));
      f_dn_ok    <= disp_num_q >= min_cand_q;
      f_excl     <= m2_excl_q;
      f_ratio    <= ratio_q;
      f_ithr     <= incon_thresh_q;
      f_minsup   <= min_support_q;
      f_rdist    <= DistW'(redun_dist_q);
      f_rthr     <= redun_thresh_q;
      f_lr_en    <= lr_en_q;
      f_lr_thr   <= lr_thresh_q;
    end
  end

  // =====================================================================
  // Input: skid buffer, head counter, bad-frame handling
  // =====================================================================
  logic        pix_valid, pix_last, pix_pop;
  logic [31:0] pix_data;       // bytes 2, 3 (prior) are not used here
  logic [15:0] prior_unused;
  assign prior_unused = pix_data[31:16];
  axis_skid_buffer #(.DataWidth(33)) u_in (
    .clk_i, .rst_ni(rst_core_n),
    .s_valid_i(s_axis_pix_tvalid), .s_ready_o(s_axis_pix_tready), .s_data_i({s_axis_pix_tlast, s_axis_pix_tdata}),
    .m_valid_o(pix_valid), .m_ready_i(pix_pop), .m_data_o({pix_last, pix_data}));

  logic [XW-1:0] hx_q;
  logic [YW-1:0] hy_q;
  logic          short_q, drop_q;
  logic          in_rows_q;      // hy_q <= f_hlast, kept as a flag: off the adv path
  logic          need_px, px_from_in, px_ok, head_last_px;

  assign need_px      = state_q == S_RUN && in_rows_q;
  assign px_from_in   = need_px && !short_q;
  assign px_ok        = !px_from_in || (pix_valid && !drop_q);
  assign head_last_px = hx_q == f_wm1 && hy_q == f_hlast;
  assign adv          = (state_q == S_PURGE) ||
                        (state_q == S_RUN && !packer_busy && out_ready && px_ok);
  assign pix_pop      = drop_q || (adv && px_from_in);

  assign ev_short = adv && px_from_in && pix_last && !head_last_px;
  assign ev_long  = adv && px_from_in && !pix_last && head_last_px;

  always_ff @(posedge clk_i) begin
    if (!rst_core_n) begin
      hx_q    <= '0;
      hy_q    <= YW'(YOff);
      in_rows_q <= 1'b0;
      short_q <= 1'b0;
      drop_q  <= 1'b0;
    end else begin
      if (start_take) begin
        hx_q    <= '0;
        hy_q    <= YW'(YOff);
        in_rows_q <= 1'b1;             // a frame that runs has HEIGHT >= 1
        short_q <= 1'b0;
      end else if (adv && state_q == S_RUN) begin
        if (hx_q == f_wm1) begin
          hx_q <= '0;
          hy_q <= hy_q + 1;
          if (hy_q == f_hlast) in_rows_q <= 1'b0;
        end else begin
          hx_q <= hx_q + 1;
        end
      end
      if (ev_short) short_q <= 1'b1;
      if (ev_long) drop_q <= 1'b1;
      else if (drop_q && pix_valid && pix_last) drop_q <= 1'b0;
    end
  end

  // Head position -> census centre (x - Rs, y - Rs), live bit.
  logic [XW-1:0] cx_h;
  logic [YW-1:0] cy_h;
  logic          live_h;
  logic [7:0]    pl, pr;
  always_comb begin
    if (hx_q >= XW'(Rs)) begin
      cx_h = hx_q - XW'(Rs);
      cy_h = hy_q - YW'(Rs);
    end else begin
      cx_h = hx_q + f_w_rs;
      cy_h = hy_q - YW'(Rs + 1);
    end
    live_h = state_q == S_RUN && (hy_q < f_live_y || (hy_q == f_live_y && hx_q <= XW'(LiveX)));
    pl = px_from_in ? pix_data[7:0] : 8'd0;
    pr = px_from_in ? pix_data[15:8] : 8'd0;
  end

  // =====================================================================
  // F1: census of L and R (one line buffer of {R, L}), 3 cycles
  // =====================================================================
  localparam int unsigned N = SupportWindow;
  logic [N*16-1:0]   col_lr;
  logic [N*8-1:0]    col_l, col_r;
  logic [N*N*8-1:0]  win_l, win_r;
  logic [Bits-1:0]   desc_l, desc_r;

  line_buffer #(.DataWidth(16), .Rows(N - 1), .Depth(MaxWidth)) u_lb (
    .clk_i, .en_i(adv), .addr_i(hx_q[AW-1:0]), .data_i({pr, pl}), .col_o(col_lr));
  always_comb begin
    for (int i = 0; i < N; i++) begin
      col_l[i*8 +: 8] = col_lr[i*16 +: 8];
      col_r[i*8 +: 8] = col_lr[i*16 + 8 +: 8];
    end
  end
  window_regs #(.DataWidth(8), .Rows(N), .Cols(N)) u_win_l (.clk_i, .en_i(adv), .col_i(col_l), .win_o(win_l));
  window_regs #(.DataWidth(8), .Rows(N), .Cols(N)) u_win_r (.clk_i, .en_i(adv), .col_i(col_r), .win_o(win_r));
  census #(.Window(N), .PixWidth(8)) u_cen_l (.clk_i, .en_i(adv), .win_i(win_l), .desc_o(desc_l));
  census #(.Window(N), .PixWidth(8)) u_cen_r (.clk_i, .en_i(adv), .win_i(win_r), .desc_o(desc_r));

  // Centre information, delayed 3 cycles to meet the descriptors.
  localparam int unsigned PW = 1 + XW + YW;   // live, x, y
  logic [PW-1:0] pos_d [0:2];
  always_ff @(posedge clk_i) begin
    if (adv) begin
      pos_d[0] <= {live_h, cx_h, cy_h};
      pos_d[1] <= pos_d[0];
      pos_d[2] <= pos_d[1];
    end
  end
  logic [XW-1:0] cx_c;
  logic [YW-1:0] cy_c;
  logic          interior, row_first, grow, match_ok;
  assign cx_c = pos_d[2][YW +: XW];
  assign cy_c = pos_d[2][0 +: YW];
  assign interior  = cx_c >= XW'(Rs) && cx_c <= f_xint_max && cy_c >= YW'(YOff + Rs) && cy_c <= f_yint_max;
  assign row_first = cx_c <= XW'(Rs);
  assign grow      = cx_c < f_xgrow;
  assign match_ok  = interior && cx_c >= f_xcand && f_dn_ok;

  // =====================================================================
  // F2: support matching and its left-right check, D + 10 cycles (Ws 9)
  // =====================================================================
  logic          s_valid;
  logic [7:0]    s_d;
  logic [PW-1:0] s_pos;
  support_matcher #(.NumDisp(NumDisp), .Bits(Bits), .InfoWidth(PW)) u_match (
    .clk_i, .en_i(adv), .desc_l_i(desc_l), .desc_r_i(desc_r), .row_first_i(row_first),
    .grow_i(grow), .interior_i(interior), .ok_i(match_ok), .info_i(pos_d[2]), .excl_i(f_excl),
    .ratio_i(f_ratio), .lr_en_i(f_lr_en), .lr_thresh_i(f_lr_thr),
    .s_valid_o(s_valid), .s_d_o(s_d), .info_o(s_pos));

  // =====================================================================
  // F3: consistency (7 cycles), redundancy (2 cycles)
  // =====================================================================
  logic          c_valid, c_live;
  logic [7:0]    c_d;
  logic [XW-1:0] c_x;
  logic [YW-1:0] c_y;
  consistency_window #(.Q(Q), .MaxWidth(MaxWidth), .XW(XW), .YW(YW), .YOff(YOff), .InfoWidth(1)) u_cons (
    .clk_i, .en_i(adv), .s_valid_i(s_valid), .s_d_i(s_d), .x_i(s_pos[YW +: XW]), .y_i(s_pos[0 +: YW]),
    .info_i(s_pos[PW-1]), .w_i(f_w), .h_i(f_h), .thresh_i(f_ithr), .min_support_i(f_minsup),
    .c_valid_o(c_valid), .c_d_o(c_d), .x_o(c_x), .y_o(c_y), .info_o(c_live));

  logic          k_valid, k_live;
  logic [7:0]    k_d;
  logic [XW-1:0] k_x;
  logic [YW-1:0] k_y;
  redundancy_check #(.RedunDistMax(RedunDistMax), .MaxWidth(MaxWidth), .XW(XW), .YW(YW), .YOff(YOff),
                     .InfoWidth(1)) u_redun (
    .clk_i, .en_i(adv), .c_valid_i(c_valid), .c_d_i(c_d), .x_i(c_x), .y_i(c_y), .info_i(c_live),
    .dist_i(f_rdist), .thresh_i(f_rthr),
    .k_valid_o(k_valid), .k_d_o(k_d), .x_o(k_x), .y_o(k_y), .info_o(k_live));

  // =====================================================================
  // F4: records, output skid buffer
  // =====================================================================
  logic        rec_valid, rec_last, k_last, k_y_in;
  logic [31:0] rec_data;
  logic [XW-1:0] k_row;
  assign k_row  = XW'(k_y - YW'(YOff));
  assign k_y_in = k_y >= YW'(YOff) && k_y <= f_hlast;
  assign k_last = k_live && k_x == f_wm1 && k_y == f_hlast;

  record_packer #(.CountWidth(24)) u_pack (
    .clk_i, .rst_ni(rst_core_n), .start_i(start_take), .en_i(adv && state_q == S_RUN),
    .kept_i(k_valid && k_live && k_y_in), .x_i(k_x), .y_i(k_row), .d_i(k_d),
    .last_i(k_last), .abort_i(start_take && !cfg_ok), .ready_i(out_ready),
    .valid_o(rec_valid), .data_o(rec_data), .last_o(rec_last),
    .busy_o(packer_busy), .done_o(packer_done), .count_o(points));

  axis_skid_buffer #(.DataWidth(33)) u_out (
    .clk_i, .rst_ni(rst_core_n),
    .s_valid_i(rec_valid), .s_ready_o(out_ready), .s_data_i({rec_last, rec_data}),
    .m_valid_o(m_axis_sup_tvalid), .m_ready_i(m_axis_sup_tready), .m_data_o({m_axis_sup_tlast, m_axis_sup_tdata}));

  assign ev_config = start_take && !cfg_ok;
  assign ev_done   = packer_done && state_q == S_RUN;

  // =====================================================================
  // Counters
  // =====================================================================
  always_ff @(posedge clk_i) begin
    if (!rst_core_n) begin
      cycles_q     <= '0;
      in_stalls_q  <= '0;
      out_stalls_q <= '0;
      frames_q     <= '0;
    end else begin
      if (start_take && cfg_ok) begin
        cycles_q     <= '0;
        in_stalls_q  <= '0;
        out_stalls_q <= '0;
      end else if (state_q == S_RUN) begin
        cycles_q <= cycles_q + 1;
        if (px_from_in && !(pix_valid && !drop_q)) in_stalls_q <= in_stalls_q + 1;
        if (m_axis_sup_tvalid && !m_axis_sup_tready) out_stalls_q <= out_stalls_q + 1;
      end
      if (ev_done) frames_q <= frames_q + 1;
    end
  end

`ifndef SYNTHESIS
  a_in_rows : assert property (@(posedge clk_i) disable iff (!rst_core_n)
    state_q == S_RUN |-> in_rows_q == (hy_q <= f_hlast));
  a_pix_never_lost : assert property (@(posedge clk_i) disable iff (!rst_core_n)
    pix_pop |-> pix_valid || !px_from_in || drop_q);
  a_out_accepts : assert property (@(posedge clk_i) disable iff (!rst_core_n)
    rec_valid |-> out_ready);
`endif
endmodule
