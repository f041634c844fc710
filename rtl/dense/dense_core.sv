// dense_core: the F5 datapath and its frame control (SPEC §9, §10), without
// the register interface. One "step" per enabled cycle moves the whole
// pipeline by one pixel: the input side consumes pixel s of the frame (or a
// zero after a short frame, or nothing past the end), stage 0 describes the
// census centre p = s - (rd*W + rd), and the output side emits centre p once
// it has passed the left-right check. Steps stall (all stages together)
// while the pixel input is empty, while the grid row of the centre is not
// loaded, or while the output skid buffer is full.
//
// Stages of centre p (k = steps after stage 0; every block latency comes
// from elas_latency_pkg):
//   Lc       census of L and R (stereo_census, Lc = 3)
//   Lc..Sh   XOR with the D delayed right descriptors, popcount_split (Lp steps)
//   Sh-1     grid mask read, prior (delayed through block RAM), dmax
//   Se=Sh+1  penalised cost per lane (dense_cost)
//   Se..St   argmin, ties to the smallest d (min_tree, Lt steps)
//   St..     sub-pixel offset (dense_subpixel, Ls steps; SUBPIXEL_EN)
//   Se       LR accumulators; left result delayed to Sr = Se + D + 1
//   Sr+1     LR verdict (lr_check), DISP16 pushed into the output skid
//            buffer, or into the 3x3 median (dense_median, MEDIAN = 3), which pushes the
//            centre W + 12 steps later
//
// start_i with a configuration outside SPEC §10 pulses err_config_o and
// does not start. Error pulses: err_short/long (pixel), err_short/long_grid.
`include "elas_assert.svh"

module dense_core #(
  parameter int unsigned MaxWidth       = 2048,
  parameter int unsigned MaxHeight      = 2047,
  parameter int unsigned NumDisp        = 128,
  parameter int unsigned DenseWindow    = 5,
  parameter int unsigned MaxGridCols    = MaxWidth / 4,
  parameter int unsigned MaxPlaneRadius = 7,
  parameter int unsigned LutLanes       = 0,   // popcount_split: lanes with LUT level A
  parameter int unsigned DispWidth      = $clog2(NumDisp),
  parameter int unsigned CntWidth       = 32
) (
  input  logic        clk_i,
  input  logic        rst_ni,
  // configuration (sampled at start_i)
  input  logic        start_i,
  input  logic [15:0] width_i,
  input  logic [15:0] height_i,
  input  logic [15:0] disp_num_i,
  input  logic [7:0]  grid_size_i,
  input  logic [7:0]  plane_radius_i,
  input  logic [63:0] pen_i,
  input  logic [7:0]  pen_out_i,
  input  logic        lr_en_i,
  input  logic [7:0]  lr_thresh_i,
  input  logic        subpixel_en_i,
  input  logic [7:0]  median_i,         // 0 = off, 3 = 3x3
  // streams
  input  logic        s_axis_pix_tvalid,
  output logic        s_axis_pix_tready,
  input  logic [31:0] s_axis_pix_tdata,
  input  logic        s_axis_pix_tlast,
  input  logic        s_axis_grid_tvalid,
  output logic        s_axis_grid_tready,
  input  logic [63:0] s_axis_grid_tdata,
  input  logic        s_axis_grid_tlast,
  output logic        m_axis_disp_tvalid,
  input  logic        m_axis_disp_tready,
  output logic [15:0] m_axis_disp_tdata,
  output logic        m_axis_disp_tlast,
  // status
  output logic                busy_o,
  output logic                done_o,          // pulse: last output beat taken
  output logic                err_config_o,
  output logic                err_short_o,
  output logic                err_long_o,
  output logic                err_short_grid_o,
  output logic                err_long_grid_o,
  // frame counters (elas_ctrl counts): clear at go, one event per cycle
  output logic                cnt_clear_o,
  output logic                cycle_inc_o,
  output logic                in_stall_inc_o,
  output logic                out_stall_inc_o,
  output logic [CntWidth-1:0] points_o
);
  // ---- derived parameters ------------------------------------------------
  localparam int unsigned Rd        = (DenseWindow - 1) / 2;
  localparam int unsigned Bits      = DenseWindow * DenseWindow - 1;
  localparam int unsigned HamWidth  = $clog2(Bits + 1);
  localparam int unsigned CostWidth = $clog2(Bits + 255 + 2);
  localparam int unsigned MaxCost   = Bits + 255;                // larger: not a candidate (dense_cost)
  localparam int unsigned XWidth    = $clog2(MaxWidth);
  localparam int unsigned DimWidth  = 13;                       // W, H <= 4095
  localparam int unsigned PosWidth  = 14;                       // signed centre position
  localparam int unsigned ColWidth  = $clog2(MaxGridCols);
  localparam int unsigned RowWidth  = 12;
  // Block latencies (elas_latency_pkg): census, popcount_split (any
  // LutLanes), min_tree (1 level per stage), dense_subpixel, lr_check.
  localparam int unsigned Lc        = elas_latency_pkg::stereo_census_latency(DenseWindow);
  localparam int unsigned Lp        = elas_latency_pkg::popcount_split_latency(Bits);
  localparam int unsigned Sh        = Lc + Lp;
  localparam int unsigned Lt        = elas_latency_pkg::min_tree_latency(NumDisp, 1);
  localparam int unsigned Ls        = elas_latency_pkg::dense_subpixel_latency(NumDisp);
  localparam int unsigned Llr       = elas_latency_pkg::lr_check_latency(NumDisp);
  localparam int unsigned DlDelay   = NumDisp - Lt - Ls;          // delay_ram offset: St + Ls -> Sr
  localparam int unsigned ValWidth  = DispWidth + 4;              // 16 d + f
  localparam int unsigned DlDepth   = 1 << $clog2(DlDelay + 1);
  localparam int unsigned PriorDepth = 1 << $clog2(Rd * MaxWidth + Rd + Sh);
  localparam int unsigned PriorAddr  = $clog2(PriorDepth);
  // Steps after reset until the {emit, last} side band at the output has
  // crossed only reset or written stages (warmup_gate): from the reset
  // register side_e_q through min_tree (Lt), dense_subpixel (Ls), the
  // left-result delay RAM (DlDelay + 1) and the LR check (Llr), plus one.
  // Pushes before that are stale; a real pixel comes out after rd rows
  // more, so none is masked (a larger count lost the first pixels of a
  // first frame narrower than ~(D + Sh) / rd). The median's flags (11
  // un-reset steps) are flushed by then too: it counts nothing before warm.
  localparam int unsigned WarmSteps  = Lt + Ls + DlDelay + 1 + Llr + 1;
  localparam int unsigned MetaWidth  = 3 + DispWidth + ColWidth + RowWidth;

  // ---- configuration -------------------------------------------------------
  // START is checked one cycle late (cfg_ok_q is registered), so the range
  // compares stay off the control paths; the register block cannot change
  // the configuration between the START write and the next cycle.
  logic [DimWidth-1:0]  w_q, h_q, wm1_q, hm1_q;
  logic [DispWidth-1:0] dmax_lim_q;            // DISP_NUM - 1
  logic [6:0]           g_q, gm1_q;
  logic [2:0]           radius_q;
  logic [63:0]          pen_q;
  logic [7:0]           pen_out_q, lr_thresh_q;
  logic                 lr_en_q, subpixel_en_q, median_en_q;
  logic [PriorAddr-1:0] prior_delay_q;
  // Centre positions where a row/column flag changes (the step after).
  logic [DimWidth-1:0]        col_iend_q;      // W - rd - 1
  logic signed [PosWidth-1:0] row_iend_q;      // H - rd - 1
  logic signed [PosWidth-1:0] row_pre_last_q;  // H - 2
  logic signed [PosWidth-1:0] row_last_q;      // H - 1

  logic cfg_ok, cfg_ok_q, start_q, go;
  assign cfg_ok = width_i >= 16'(DenseWindow) && width_i <= 16'(MaxWidth) &&
                  height_i >= 16'(DenseWindow) && height_i <= 16'(MaxHeight) &&
                  disp_num_i >= 16'd16 && disp_num_i <= 16'(NumDisp) &&
                  grid_size_i >= 8'd4 && grid_size_i <= 8'd64 &&
                  32'(width_i) <= 32'(MaxGridCols) * 32'(grid_size_i) &&
                  plane_radius_i <= 8'(MaxPlaneRadius) &&
                  (median_i == 8'd0 || median_i == 8'd3);

  logic busy_q, run_q;
  assign go           = start_q && cfg_ok_q;
  assign err_config_o = start_q && !cfg_ok_q;

  always_ff @(posedge clk_i) begin
    if (!rst_ni) begin
      start_q  <= 1'b0;
      cfg_ok_q <= 1'b0;
    end else begin
      start_q  <= start_i && !busy_q && !start_q;
      cfg_ok_q <= cfg_ok;
    end
  end

  always_ff @(posedge clk_i) begin
    if (go) begin
      w_q            <= DimWidth'(width_i);
      h_q            <= DimWidth'(height_i);
      wm1_q          <= DimWidth'(width_i - 1'b1);
      hm1_q          <= DimWidth'(height_i - 1'b1);
      dmax_lim_q     <= DispWidth'(disp_num_i - 1'b1);
      g_q            <= 7'(grid_size_i);
      gm1_q          <= 7'(grid_size_i - 1'b1);
      radius_q       <= 3'(plane_radius_i);
      pen_q          <= pen_i;
      pen_out_q      <= pen_out_i;
      lr_en_q        <= lr_en_i;
      lr_thresh_q    <= lr_thresh_i;
      subpixel_en_q  <= subpixel_en_i;
      median_en_q    <= median_i == 8'd3;
      prior_delay_q  <= PriorAddr'(32'(Rd) * 32'(width_i) + 32'(Rd + Sh - 3));
      col_iend_q     <= DimWidth'(width_i - 16'(Rd + 1));
      row_iend_q     <= PosWidth'(height_i - 16'(Rd + 1));
      row_pre_last_q <= PosWidth'(height_i - 16'd2);
      row_last_q     <= PosWidth'(height_i - 16'd1);
    end
  end

  // ---- step control --------------------------------------------------------
  logic adv, pix_ok, grid_ok, out_ok;
  assign adv = run_q && pix_ok && grid_ok && out_ok;

  // ---- pixel input (axis_frame_guard: skid buffer, SPEC §10 bad frames) ---
  logic        pin_valid, pin_ready;
  logic [31:0] pin_data;    // zeros after a short frame
  logic [DimWidth-1:0] in_x_q, in_y_q;
  logic past_end_q;
  logic need_pix, in_last, take_pix;
  logic [31:0] pix;

  assign need_pix  = !past_end_q;
  assign pix_ok    = !need_pix || pin_valid;
  assign pin_ready = run_q && need_pix && grid_ok && out_ok;
  assign take_pix  = adv && need_pix;
  assign in_last   = in_x_q == wm1_q && in_y_q == hm1_q;
  assign pix       = take_pix ? pin_data : 32'd0;
  logic [6:0] pix_flags_unused;   // prior flag bits 1..7 are reserved (0)
  assign pix_flags_unused = pix[31:25];

  axis_frame_guard #(.DataWidth(32), .Skid(1'b1)) u_pix_guard (
    .clk_i, .rst_ni, .start_i(go),
    .s_valid_i(s_axis_pix_tvalid), .s_ready_o(s_axis_pix_tready), .s_data_i(s_axis_pix_tdata),
    .s_last_i(s_axis_pix_tlast),
    .valid_o(pin_valid), .ready_i(pin_ready), .data_o(pin_data), .last_i(in_last),
    .err_short_o, .err_long_o);

  always_ff @(posedge clk_i) begin
    if (!rst_ni) begin
      in_x_q     <= '0;
      in_y_q     <= '0;
      past_end_q <= 1'b1;
    end else if (go) begin
      in_x_q     <= '0;
      in_y_q     <= '0;
      past_end_q <= 1'b0;
    end else if (adv && !past_end_q) begin
      if (in_last) past_end_q <= 1'b1;
      if (in_x_q == wm1_q) begin
        in_x_q <= '0;
        in_y_q <= in_y_q + 1'b1;
      end else begin
        in_x_q <= in_x_q + 1'b1;
      end
    end
  end

  // ---- stage 0: census centre position -------------------------------------
  // Position counters and flags kept as registers that change on equality
  // events, so that no magnitude compare sits on the step-enable path.
  logic [DimWidth-1:0]        cx_q;
  logic signed [PosWidth-1:0] cy_q;
  logic                 icol_q, erow_q, irow_q, lrow_q;  // interior col; emit/interior/last row
  logic [DispWidth-1:0] dmax_q;                          // min(cx - rd, DISP_NUM - 1)
  logic [6:0]           remx_q, remy_q;
  logic [ColWidth-1:0]  gx_q;
  logic [RowWidth-1:0]  gy_q;
  logic                 wrap;

  assign wrap = cx_q == wm1_q;

  always_ff @(posedge clk_i) begin
    if (!rst_ni) begin
      erow_q <= 1'b0;
      lrow_q <= 1'b0;
    end else if (go) begin
      // p = -(rd*W + rd) = (-rd-1)*W + (W - rd): no row flag is set.
      cx_q   <= DimWidth'(width_i - 16'(Rd));
      cy_q   <= -PosWidth'(Rd + 1);
      icol_q <= 1'b0;
      erow_q <= 1'b0;
      irow_q <= 1'b0;
      lrow_q <= 1'b0;
    end else if (adv) begin
      if (wrap) begin
        cx_q   <= '0;
        icol_q <= 1'b0;   // rd >= 1
        dmax_q <= '0;
        gx_q   <= '0;
        remx_q <= '0;
        cy_q   <= cy_q + 1;
        if (cy_q == -1) erow_q <= 1'b1;
        else if (cy_q == row_last_q) erow_q <= 1'b0;
        if (cy_q == PosWidth'(Rd) - 1) irow_q <= 1'b1;
        else if (cy_q == row_iend_q) irow_q <= 1'b0;
        if (cy_q == row_pre_last_q) lrow_q <= 1'b1;
        else if (cy_q == row_last_q) lrow_q <= 1'b0;
        if (cy_q == -1) begin
          gy_q   <= '0;
          remy_q <= '0;
        end else if (remy_q == gm1_q) begin
          gy_q   <= gy_q + 1'b1;
          remy_q <= '0;
        end else begin
          remy_q <= remy_q + 1'b1;
        end
      end else begin
        cx_q <= cx_q + 1'b1;
        if (cx_q == DimWidth'(Rd - 1)) icol_q <= 1'b1;
        else if (cx_q == col_iend_q) icol_q <= 1'b0;
        if (icol_q && dmax_q != dmax_lim_q) dmax_q <= dmax_q + 1'b1;
        if (remx_q == gm1_q) begin
          gx_q   <= gx_q + 1'b1;
          remx_q <= '0;
        end else begin
          remx_q <= remx_q + 1'b1;
        end
      end
    end
  end

  logic emit0, last0, interior0;
  logic [DispWidth-1:0] dmax0;
  assign emit0     = erow_q;
  assign last0     = lrow_q && wrap;
  assign interior0 = icol_q && irow_q;
  assign dmax0     = dmax_q;

  // The centre's cell row is never beyond the rows loaded (it only enters
  // row g once rows_loaded > g), and the buffer loads at most two rows past
  // the reader (which is at gy_q or one row behind), so rows_loaded - gy_q
  // is 0, 1 or 2 (asserted below) and "loaded" is an inequality of the two
  // low bits: one LUT on the path into adv.
  logic [RowWidth-1:0] rows_loaded;
  assign grid_ok = !emit0 || rows_loaded[1:0] != gy_q[1:0];

  // Stage metadata pipe 1 .. Sh-1: {emit, last, interior, dmax, gx, gy}.
  logic [MetaWidth-1:0] meta_q [1:Sh-1];
  always_ff @(posedge clk_i) begin
    if (!rst_ni) begin
      for (int k = 1; k < Sh; k++) meta_q[k] <= '0;
    end else if (adv) begin
      meta_q[1] <= {emit0, last0, interior0, dmax0, gx_q, gy_q};
      for (int k = 2; k < Sh; k++) meta_q[k] <= meta_q[k-1];
    end
  end

  logic                 emit_r, last_r, interior_r;
  logic [DispWidth-1:0] dmax_r;
  logic [ColWidth-1:0]  gx_r;
  logic [RowWidth-1:0]  gy_r;
  assign {emit_r, last_r, interior_r, dmax_r, gx_r, gy_r} = meta_q[Sh-1];

  // ---- grid masks ------------------------------------------------------------
  // The buffer starts one cycle after go, once w_q/h_q/g_q hold the new
  // frame (stage 0 needs no mask before it has stepped rd rows).
  logic [RowWidth-1:0] read_row_q;
  logic [NumDisp-1:0]  mask;
  logic                grid_start_q;
  always_ff @(posedge clk_i) begin
    if (!rst_ni || go) read_row_q <= '0;
    else if (adv && emit_r) read_row_q <= gy_r;
    grid_start_q <= rst_ni && go;
  end

  dense_grid_buffer #(.NumDisp(NumDisp), .MaxGridCols(MaxGridCols), .DimWidth(DimWidth),
                      .RowWidth(RowWidth)) u_grid (
    .clk_i, .rst_ni,
    .start_i(grid_start_q), .width_i(w_q), .height_i(h_q), .grid_size_i(g_q),
    .s_axis_grid_tvalid, .s_axis_grid_tready, .s_axis_grid_tdata, .s_axis_grid_tlast,
    .read_row_i(read_row_q), .rows_loaded_o(rows_loaded),
    .rd_en_i(adv), .rd_bank_i(gy_r[0]), .rd_col_i(gx_r), .mask_o(mask),
    .err_short_o(err_short_grid_o), .err_long_o(err_long_grid_o)
  );

  // ---- prior: delayed to stage Sh-2 in block RAM, registered into Sh-1 --------
  logic [8:0] prior_ram, prior_r;   // {present, mu}
  delay_ram #(.Width(9), .Depth(PriorDepth)) u_prior_delay (
    .clk_i, .en_i(adv), .delay_i(prior_delay_q), .data_i({pix[24], pix[23:16]}), .data_o(prior_ram)
  );
  always_ff @(posedge clk_i) begin
    if (adv) prior_r <= prior_ram;
  end

  // ---- census of L and R (Lc steps) ---------------------------------------------
  logic [Bits-1:0] desc_l, desc_r;
  stereo_census #(.Window(DenseWindow), .Depth(MaxWidth)) u_census (
    .clk_i, .en_i(adv), .addr_i(XWidth'(in_x_q)), .pix_l_i(pix[7:0]), .pix_r_i(pix[15:8]),
    .desc_l_o(desc_l), .desc_r_o(desc_r));

  // ---- Hamming lanes: cR(p - d) for d = 1 .. D-1 from a shift register -------
  logic [(NumDisp-1)*Bits-1:0] rsh_q;
  always_ff @(posedge clk_i) begin
    if (adv) rsh_q <= {rsh_q[(NumDisp-2)*Bits-1:0], desc_r};
  end

  logic [NumDisp*HamWidth-1:0] ham;
  logic                        ham_user_unused;
  // XOR and adder tree in DSP slices (the dense core's LUTs go to the
  // penalties, the argmin and the left-right check), but for the first
  // LutLanes lanes, whose first adder level is in LUTs (fewer DSP slices).
  popcount_split #(.Lanes(NumDisp), .Width(Bits), .UserWidth(1), .LutLanes(LutLanes)) u_pc (
    .clk_i, .en_i(adv), .a_i({NumDisp{desc_l}}), .b_i({rsh_q, desc_r}), .user_i(1'b0), .count_o(ham),
    .user_o(ham_user_unused));

  // ---- costs ---------------------------------------------------------------------
  logic [NumDisp*CostWidth-1:0] cost;
  dense_cost #(.NumDisp(NumDisp), .HamWidth(HamWidth), .CostWidth(CostWidth)) u_cost (
    .clk_i, .en_i(adv),
    .mu_i(prior_r[7:0]), .mu_valid_i(prior_r[8]), .dmax_i(dmax_r), .interior_i(interior_r),
    .plane_radius_i(radius_q), .pen_i(pen_q), .pen_out_i(pen_out_q),
    .ham_i(ham), .mask_i(mask), .cost_o(cost)
  );

  // {emit, last} from Sh-1 to Se alongside the costs.
  logic [1:0] side_h_q, side_e_q;
  always_ff @(posedge clk_i) begin
    if (!rst_ni) begin
      side_h_q <= '0;
      side_e_q <= '0;
    end else if (adv) begin
      side_h_q <= {emit_r, last_r};
      side_e_q <= side_h_q;
    end
  end

  // ---- argmin (left result) ------------------------------------------------------
  logic                  tree_valid_unused;
  logic [CostWidth-1:0]  tree_min;
  logic [DispWidth-1:0]  tree_idx;
  logic [1:0]            tree_side;
  logic [NumDisp-1:0]    tap_valid_unused;
  logic [NumDisp*CostWidth-1:0] tap_min_unused;
  min_tree #(.Lanes(NumDisp), .ValWidth(CostWidth), .UserWidth(2), .LevelsPerStage(1)) u_tree (
    .clk_i, .en_i(adv), .valid_i('1), .val_i(cost), .user_i(side_e_q),
    .valid_o(tree_valid_unused), .min_o(tree_min), .idx_o(tree_idx), .user_o(tree_side),
    .tap_valid_o(tap_valid_unused), .tap_min_o(tap_min_unused)
  );

  // ---- sub-pixel offset: 16 dL + f ---------------------------------------------
  logic [ValWidth-1:0]  sp_value;
  logic [CostWidth-1:0] sp_min;
  logic [DispWidth-1:0] sp_idx;
  logic [1:0]           sp_side;
  dense_subpixel #(.NumDisp(NumDisp), .CostWidth(CostWidth), .MaxCost(MaxCost), .CostDelay(Lt),
                   .UserWidth(2)) u_subpixel (
    .clk_i, .en_i(adv), .enable_i(subpixel_en_q), .cost_i(cost),
    .min_i(tree_min), .idx_i(tree_idx), .user_i(tree_side),
    .value_o(sp_value), .min_o(sp_min), .idx_o(sp_idx), .user_o(sp_side)
  );

  // Left result delayed to Sr: {valid, dL, emit, last, 16 dL + f}.
  localparam int unsigned DlWidth = DispWidth + 3 + ValWidth;
  logic [DlWidth-1:0] dl_r;
  delay_ram #(.Width(DlWidth), .Depth(DlDepth)) u_dl_delay (
    .clk_i, .en_i(adv), .delay_i($clog2(DlDepth)'(DlDelay)),
    .data_i({sp_min <= CostWidth'(MaxCost), sp_idx, sp_side, sp_value}), .data_o(dl_r)
  );

  // ---- left-right check ----------------------------------------------------------
  logic                 lr_ok;
  logic [DispWidth-1:0] lr_disp_unused;   // the value carries it
  logic [1:0]           lr_side;
  logic [ValWidth-1:0]  lr_value;
  lr_check #(.NumDisp(NumDisp), .CostWidth(CostWidth), .MaxCost(MaxCost), .UserWidth(2 + ValWidth)) u_lr (
    .clk_i, .en_i(adv), .lr_en_i(lr_en_q), .lr_thresh_i(lr_thresh_q), .cost_i(cost),
    .dl_valid_i(dl_r[DlWidth-1]), .dl_i(dl_r[DlWidth-2 -: DispWidth]), .user_i(dl_r[ValWidth+1:0]),
    .ok_o(lr_ok), .disp_o(lr_disp_unused), .user_o({lr_side, lr_value})
  );

  // The delay RAM and the un-reset stages hold stale beats after reset.
  logic warm;
  warmup_gate #(.Steps(WarmSteps)) u_warm (.clk_i, .rst_ni, .en_i(adv), .warm_o(warm));

  // ---- median (MEDIAN = 3) -----------------------------------------------------------
  // It sees only the frames it filters: a frame without it would leave its
  // window flags mid-frame for the next one.
  logic        med_emit, med_last;
  logic [15:0] med_word;
  dense_median #(.MaxWidth(MaxWidth), .DispWidth(DispWidth), .DimWidth(DimWidth)) u_median (
    .clk_i, .rst_ni, .start_i(go), .width_i(DimWidth'(width_i)), .height_i(DimWidth'(height_i)),
    .en_i(adv), .in_emit_i(warm && median_en_q && lr_side[1]), .in_ok_i(lr_ok), .in_value_i(lr_value),
    .out_emit_o(med_emit), .out_last_o(med_last), .out_word_o(med_word)
  );

  // ---- output --------------------------------------------------------------------
  logic        push, out_last;
  logic [15:0] out_word;
  assign push     = adv && warm && (median_en_q ? med_emit : lr_side[1]);
  assign out_last = median_en_q ? med_last : lr_side[0];
  assign out_word = median_en_q ? med_word : lr_ok ? 16'(lr_value) : 16'hFFFF;

  axis_skid_buffer #(.DataWidth(17)) u_out_skid (
    .clk_i, .rst_ni,
    .s_valid_i(push), .s_ready_o(out_ok), .s_data_i({out_last, out_word}),
    .m_valid_o(m_axis_disp_tvalid), .m_ready_i(m_axis_disp_tready), .m_data_o({m_axis_disp_tlast, m_axis_disp_tdata})
  );

  // ---- frame state and counters -------------------------------------------------
  logic frame_end;
  assign frame_end = busy_q && !run_q && m_axis_disp_tvalid && m_axis_disp_tready && m_axis_disp_tlast;
  assign busy_o    = busy_q || start_q;   // also while a START is being checked
  assign done_o    = frame_end;

  always_ff @(posedge clk_i) begin
    if (!rst_ni) begin
      busy_q <= 1'b0;
      run_q  <= 1'b0;
    end else if (go) begin
      busy_q <= 1'b1;
      run_q  <= 1'b1;
    end else begin
      if (push && out_last) run_q <= 1'b0;
      if (frame_end) busy_q <= 1'b0;
    end
  end

  // Counter events of the last frame (elas_ctrl holds CYCLES, IN_STALLS,
  // OUT_STALLS and FRAMES, counted from done_o); POINTS is counted here.
  assign cnt_clear_o     = go;
  assign cycle_inc_o     = busy_q;
  assign in_stall_inc_o  = run_q && out_ok && !(pix_ok && grid_ok);
  assign out_stall_inc_o = busy_q && m_axis_disp_tvalid && !m_axis_disp_tready;
  event_counter #(.Width(CntWidth)) u_points (
    .clk_i, .rst_ni, .clear_i(go), .inc_i(push && out_word != 16'hFFFF), .count_o(points_o));

  // (The output's AXI4-Stream rules: the skid buffer and elas_dense.)
  `ELAS_ASSERT(a_rows_ahead, emit0 |-> RowWidth'(rows_loaded - gy_q) <= RowWidth'(2))
  `ELAS_ASSERT(a_push_room, push |-> out_ok)
endmodule
