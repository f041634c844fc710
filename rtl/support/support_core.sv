// support_core: the support datapath and its frame control (SPEC F1-F4),
// without the register interface (elas_support adds it). Frame-buffer
// pixels in (s_axis_pix, byte 0 = L, byte 1 = R), support records out
// (m_axis_sup, trailer with TLAST).
//
// One raster position per clock through one pipeline that advances as a
// whole (adv): head counter -> census of L and R (line_buffer, window_regs,
// census) -> support_matcher -> consistency_window -> redundancy_check ->
// record_packer -> output skid buffer. Every position carries its
// coordinates and a "live" bit (the head is live up to the position that
// completes the last centre), so the frame ends when the packer sees the
// centre (W-1, H-1), rows past the image are generated internally (flush),
// and positions left in the pipeline are dead. After reset the first Depth
// steps bring the un-reset pipeline's stale positions to the packer: the
// warm-up gate (warmup_gate, Depth = elas_latency_pkg::support_core_latency)
// masks their live bit, the same scheme as dense_core's.
//
// start_i (taken only while !busy_o) latches the configuration inputs; it
// must come at least one cycle after they last changed (elas_ctrl takes no
// START in the cycle after a register write), because the configuration
// check (SPEC §10) is registered: a refused START pulses err_config_o and
// emits the trailer alone.
//
// Parameters: MaxWidth (power of two), MaxHeight, NumDisp (D, 16..256),
//             SupportWindow (odd, 5..13), InconWin (q >= 1),
//             RedunDistMax (>= 1); checked by elas_support.
`include "elas_assert.svh"

module support_core #(
  parameter int unsigned MaxWidth      = 2048,
  parameter int unsigned MaxHeight     = 2047,
  parameter int unsigned NumDisp       = 128,
  parameter int unsigned SupportWindow = 9,
  parameter int unsigned InconWin      = 4,
  parameter int unsigned RedunDistMax  = 8
) (
  input  logic        clk_i,
  input  logic        rst_ni,
  // configuration (latched at start_i)
  input  logic        start_i,
  input  logic [15:0] width_i,
  input  logic [15:0] height_i,
  input  logic [15:0] disp_num_i,
  input  logic [15:0] min_cand_i,
  input  logic [1:0]  m2_excl_i,
  input  logic [7:0]  ratio_i,
  input  logic [7:0]  incon_thresh_i,
  input  logic [7:0]  min_support_i,
  input  logic [7:0]  redun_dist_i,
  input  logic [7:0]  redun_thresh_i,
  input  logic        lr_en_i,
  input  logic [7:0]  lr_thresh_i,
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
  // status (pulses but busy_o)
  output logic        busy_o,
  output logic        done_o,
  output logic        err_config_o,
  output logic        err_short_o,
  output logic        err_long_o,
  // frame counters (elas_ctrl counts): clear at a frame start, events
  output logic        cnt_clear_o,
  output logic        cycle_inc_o,
  output logic        in_stall_inc_o,
  output logic        out_stall_inc_o,
  output logic [23:0] points_o
);
  localparam int unsigned Rs     = (SupportWindow - 1) / 2;
  localparam int unsigned Q      = InconWin;
  localparam int unsigned Bits   = SupportWindow * SupportWindow - 1;
  localparam int unsigned XW     = 12;
  localparam int unsigned YW     = 13;
  localparam int unsigned YOff   = 32;            // > Rs + Q + 1
  localparam int unsigned AW     = $clog2(MaxWidth);
  localparam int unsigned DistW  = $clog2(RedunDistMax + 1);
  // Steps from the head position to the record packer (D + 23 at Ws 9):
  // the positions left in the un-reset pipeline after a reset, masked by
  // the warm-up gate.
  localparam int unsigned Depth  = elas_latency_pkg::support_core_latency(SupportWindow, NumDisp, Q,
                                                                          RedunDistMax);
  localparam int unsigned LiveX  = Q + Rs - 1;    // head x of the last centre
  localparam int unsigned WMin   = (SupportWindow > Q + Rs) ? SupportWindow : Q + Rs;
  localparam int unsigned WMax   = (MaxWidth > 4095) ? 4095 : MaxWidth;

  logic        busy, ev_done, ev_config, ev_short, ev_long;
  logic [23:0] points;

  // =====================================================================
  // Control
  // =====================================================================
  typedef enum logic {S_IDLE, S_RUN} state_e;
  state_e state_q;

  // Configuration check (SPEC §10), registered off the START path (see the
  // header: the inputs are stable for a cycle before start_i).
  logic cfg_ok, cfg_ok_q;
  assign cfg_ok = cfg_ok_q;
  always_ff @(posedge clk_i) begin
    if (!rst_ni) cfg_ok_q <= 1'b0;
    else cfg_ok_q <= width_i >= 16'(WMin) && width_i <= 16'(WMax) &&
                     height_i >= 16'(SupportWindow) && height_i <= 16'(MaxHeight) &&
                     disp_num_i >= 16'd16 && disp_num_i <= 16'(NumDisp) &&
                     min_cand_i >= 16'd2 && min_cand_i <= 16'(NumDisp) &&
                     m2_excl_i <= 2'd2 && 16'(redun_dist_i) <= 16'(RedunDistMax);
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

  assign busy       = state_q != S_IDLE || packer_busy;

  always_ff @(posedge clk_i) begin
    if (!rst_ni) begin
      state_q <= S_IDLE;
    end else begin
      case (state_q)
        S_IDLE: if (start_i && cfg_ok) state_q <= S_RUN;
        S_RUN:  if (packer_done) state_q <= S_IDLE;
        default: state_q <= S_IDLE;
      endcase
    end
  end

  always_ff @(posedge clk_i) begin
    if (start_i) begin
      f_w        <= XW'(width_i);
      f_wm1      <= XW'(width_i - 16'd1);
      f_w_rs     <= XW'(width_i - 16'(Rs));
      f_h        <= XW'(height_i);
      f_xint_max <= XW'(width_i - 16'd1 - 16'(Rs));
      f_xgrow    <= XW'(16'(Rs) + disp_num_i);
      f_xcand    <= XW'(16'(Rs) + min_cand_i - 16'd1);
      f_hlast    <= YW'(16'(YOff) + height_i - 16'd1);
      f_live_y   <= YW'(16'(YOff) + height_i + 16'(Q + Rs));
      f_yint_max <= YW'(16'(YOff) + height_i - 16'd1 - 16'(Rs));
      f_dn_ok    <= disp_num_i >= min_cand_i;
      f_excl     <= m2_excl_i;
      f_ratio    <= ratio_i;
      f_ithr     <= incon_thresh_i;
      f_minsup   <= min_support_i;
      f_rdist    <= DistW'(redun_dist_i);
      f_rthr     <= redun_thresh_i;
      f_lr_en    <= lr_en_i;
      f_lr_thr   <= lr_thresh_i;
    end
  end

  // =====================================================================
  // Input: frame guard (skid buffer, SPEC §10 bad frames), head counter
  // =====================================================================
  logic        pix_valid, pix_ready;
  logic [31:0] pix_data;       // bytes 2, 3 (prior) are not used here; zeros after a short frame
  logic [15:0] prior_unused;
  assign prior_unused = pix_data[31:16];

  logic [XW-1:0] hx_q;
  logic [YW-1:0] hy_q;
  logic          in_rows_q;      // hy_q <= f_hlast, kept as a flag: off the adv path
  logic          need_px, px_ok, head_last_px;

  assign need_px      = state_q == S_RUN && in_rows_q;
  assign px_ok        = !need_px || pix_valid;
  assign head_last_px = hx_q == f_wm1 && hy_q == f_hlast;
  assign adv          = state_q == S_RUN && !packer_busy && out_ready && px_ok;
  assign pix_ready    = need_px && !packer_busy && out_ready;

  axis_frame_guard #(.DataWidth(32), .Skid(1'b1)) u_in (
    .clk_i, .rst_ni, .start_i(start_i && cfg_ok),
    .s_valid_i(s_axis_pix_tvalid), .s_ready_o(s_axis_pix_tready), .s_data_i(s_axis_pix_tdata),
    .s_last_i(s_axis_pix_tlast),
    .valid_o(pix_valid), .ready_i(pix_ready), .data_o(pix_data), .last_i(head_last_px),
    .err_short_o(ev_short), .err_long_o(ev_long));

  always_ff @(posedge clk_i) begin
    if (!rst_ni) begin
      hx_q      <= '0;
      hy_q      <= YW'(YOff);
      in_rows_q <= 1'b0;
    end else begin
      if (start_i) begin
        hx_q      <= '0;
        hy_q      <= YW'(YOff);
        in_rows_q <= 1'b1;             // a frame that runs has HEIGHT >= 1
      end else if (adv) begin
        if (hx_q == f_wm1) begin
          hx_q <= '0;
          hy_q <= hy_q + 1;
          if (hy_q == f_hlast) in_rows_q <= 1'b0;
        end else begin
          hx_q <= hx_q + 1;
        end
      end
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
    pl = need_px ? pix_data[7:0] : 8'd0;
    pr = need_px ? pix_data[15:8] : 8'd0;
  end

  // =====================================================================
  // F1: census of L and R (stereo_census, CensusLat steps)
  // =====================================================================
  logic [Bits-1:0] desc_l, desc_r;
  stereo_census #(.Window(SupportWindow), .Depth(MaxWidth)) u_census (
    .clk_i, .en_i(adv), .addr_i(hx_q[AW-1:0]), .pix_l_i(pl), .pix_r_i(pr), .desc_l_o(desc_l), .desc_r_o(desc_r));

  // Centre information, delayed CensusLat steps to meet the descriptors.
  localparam int unsigned CensusLat = elas_latency_pkg::stereo_census_latency(SupportWindow);
  localparam int unsigned PW = 1 + XW + YW;   // live, x, y
  logic [PW-1:0] pos_d [0:CensusLat-1];
  always_ff @(posedge clk_i) begin
    if (adv) begin
      pos_d[0] <= {live_h, cx_h, cy_h};
      for (int k = 1; k < CensusLat; k++) pos_d[k] <= pos_d[k-1];
    end
  end
  logic [XW-1:0] cx_c;
  logic [YW-1:0] cy_c;
  logic          interior, row_first, grow, match_ok;
  assign cx_c = pos_d[CensusLat-1][YW +: XW];
  assign cy_c = pos_d[CensusLat-1][0 +: YW];
  assign interior  = cx_c >= XW'(Rs) && cx_c <= f_xint_max && cy_c >= YW'(YOff + Rs) && cy_c <= f_yint_max;
  assign row_first = cx_c <= XW'(Rs);
  assign grow      = cx_c < f_xgrow;
  assign match_ok  = interior && cx_c >= f_xcand && f_dn_ok;

  // =====================================================================
  // F2: support matching and its left-right check
  //     (elas_latency_pkg::support_matcher_latency: D + 10 at Ws 9)
  // =====================================================================
  logic          s_valid;
  logic [7:0]    s_d;
  logic [PW-1:0] s_pos;
  support_matcher #(.NumDisp(NumDisp), .Bits(Bits), .InfoWidth(PW)) u_match (
    .clk_i, .en_i(adv), .desc_l_i(desc_l), .desc_r_i(desc_r), .row_first_i(row_first),
    .grow_i(grow), .interior_i(interior), .ok_i(match_ok), .info_i(pos_d[CensusLat-1]), .excl_i(f_excl),
    .ratio_i(f_ratio), .lr_en_i(f_lr_en), .lr_thresh_i(f_lr_thr),
    .s_valid_o(s_valid), .s_d_o(s_d), .info_o(s_pos));

  // =====================================================================
  // F3: consistency, redundancy (elas_latency_pkg: 7 and 3 steps)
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
  // Stale positions after reset: not live until Depth steps have passed.
  logic warm, k_live_w;
  warmup_gate #(.Steps(Depth)) u_warm (.clk_i, .rst_ni, .en_i(adv), .warm_o(warm));
  assign k_live_w = k_live && warm;

  logic        rec_valid, rec_last, k_last, k_y_in;
  logic [31:0] rec_data;
  logic [XW-1:0] k_row;
  assign k_row  = XW'(k_y - YW'(YOff));
  assign k_y_in = k_y >= YW'(YOff) && k_y <= f_hlast;
  assign k_last = k_live_w && k_x == f_wm1 && k_y == f_hlast;

  record_packer #(.CountWidth(24)) u_pack (
    .clk_i, .rst_ni, .start_i, .en_i(adv),
    .kept_i(k_valid && k_live_w && k_y_in), .x_i(k_x), .y_i(k_row), .d_i(k_d),
    .last_i(k_last), .abort_i(start_i && !cfg_ok), .ready_i(out_ready),
    .valid_o(rec_valid), .data_o(rec_data), .last_o(rec_last),
    .busy_o(packer_busy), .done_o(packer_done), .count_o(points));

  axis_skid_buffer #(.DataWidth(33)) u_out (
    .clk_i, .rst_ni,
    .s_valid_i(rec_valid), .s_ready_o(out_ready), .s_data_i({rec_last, rec_data}),
    .m_valid_o(m_axis_sup_tvalid), .m_ready_i(m_axis_sup_tready), .m_data_o({m_axis_sup_tlast, m_axis_sup_tdata}));

  assign ev_config = start_i && !cfg_ok;
  assign ev_done   = packer_done && state_q == S_RUN;

  // =====================================================================
  // Status and counter events
  // =====================================================================
  assign busy_o          = busy;
  assign done_o          = ev_done;
  assign err_config_o    = ev_config;
  assign err_short_o     = ev_short;
  assign err_long_o      = ev_long;
  assign points_o        = points;
  assign cnt_clear_o     = start_i && cfg_ok;
  assign cycle_inc_o     = state_q == S_RUN;
  assign in_stall_inc_o  = state_q == S_RUN && need_px && !pix_valid;
  assign out_stall_inc_o = state_q == S_RUN && m_axis_sup_tvalid && !m_axis_sup_tready;

`ifndef SYNTHESIS
  `ELAS_ASSERT(a_in_rows, state_q == S_RUN |-> in_rows_q == (hy_q <= f_hlast))
  `ELAS_ASSERT(a_out_accepts, rec_valid |-> out_ready)
  // Depth is the pipeline's length: the first position after reset (the
  // first frame's head at (0, 0), census centre (W - Rs, -Rs - 1), whose
  // consistency window centre is Q columns and Q rows earlier) reaches the
  // packer exactly when the gate opens.
  logic warm_seen_q;
  always_ff @(posedge clk_i) begin
    if (!rst_ni) warm_seen_q <= 1'b0;
    else warm_seen_q <= warm;
  end
  `ELAS_ASSERT(a_warm_depth, warm && !warm_seen_q |-> k_live && k_x == f_w_rs - XW'(Q) &&
               k_y == YW'(YOff - Rs - 1 - Q))
`endif
endmodule
