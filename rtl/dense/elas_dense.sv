// elas_dense: the dense accelerator (SPEC §9, §10) — dense_core behind the
// AXI4-Lite register map of elas_regmap_pkg: the common block (elas_ctrl:
// ID .. POINTS, START queue, STATUS, the level interrupt irq_o =
// |(STATUS & IRQ_EN), the frame counters) and the dense block here.
//
// Parameters: MaxWidth (power of two), MaxHeight, NumDisp (D), DenseWindow
//             (odd, 3..9), MaxGridCols (cells per row the grid buffer
//             holds), MaxPlaneRadius (<= 7), LutLanes (0..NumDisp: Hamming
//             lanes whose first adder level is in LUTs instead of DSP
//             slices, the DSP/LUT trade-off of popcount_split; 0 = all in
//             DSP slices; docs/hardware-resources.md says which builds fit).
// Registers hold 16 bits (WIDTH, HEIGHT, DISP_NUM), 1 bit (LR_EN,
// SUBPIXEL_EN) or 8 bits (the others);
// higher bits of a write are ignored and read back as 0. docs/registers.md.
`include "elas_assert.svh"

module elas_dense #(
  parameter int unsigned MaxWidth       = 2048,
  parameter int unsigned MaxHeight      = 2047,
  parameter int unsigned NumDisp        = 128,
  parameter int unsigned DenseWindow    = 5,
  parameter int unsigned MaxGridCols    = MaxWidth / 4,
  parameter int unsigned MaxPlaneRadius = 7,
  parameter int unsigned LutLanes       = 0
) (
  input  logic        clk_i,
  input  logic        rst_ni,
  // AXI4-Lite control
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
  output logic        irq_o
);
  // Elaboration-time parameter checks: a generate-scope $error stops the
  // simulator and Yosys alike (ctest rtl.param_checks tries each).
  if (DenseWindow % 2 != 1 || DenseWindow < 3 || DenseWindow > 9) begin : g_bad_dense_window
    $error("elas_dense: DenseWindow must be odd, 3..9");
  end
  if (MaxWidth < 16 || MaxWidth > 4096 || (MaxWidth & (MaxWidth - 1)) != 0) begin : g_bad_max_width
    $error("elas_dense: MaxWidth must be a power of two, 16..4096");
  end
  if (NumDisp < 16 || NumDisp > 256) begin : g_bad_num_disp
    $error("elas_dense: NumDisp must be 16..256");
  end
  if (MaxPlaneRadius > 7) begin : g_bad_plane_radius
    $error("elas_dense: MaxPlaneRadius must be 0..7 (PLANE_RADIUS is 3 bits in the core)");
  end
  if (LutLanes > NumDisp) begin : g_bad_lut_lanes
    $error("elas_dense: LutLanes must be 0..NumDisp");
  end
  if (MaxGridCols < 1) begin : g_bad_grid_cols
    $error("elas_dense: MaxGridCols must be >= 1");
  end

  // SPEC §9 default penalties for this window: R[i] = R0[i] * Wd^2 / 25.
  function automatic logic [7:0] reward(input int unsigned i);
    int unsigned r0;
    case (i)
      0: r0 = 16;
      1: r0 = 11;
      2: r0 = 7;
      3: r0 = 3;
      4: r0 = 1;
      default: r0 = 0;
    endcase
    reward = 8'(r0 * DenseWindow * DenseWindow / 25);
  endfunction

  // ---- register block (common part: elas_ctrl) ---------------------------------
  logic        rst_core_n, start, busy, done, err_config, err_short, err_long, err_short_grid, err_long_grid;
  logic        cnt_clear, cycle_inc, in_stall_inc, out_stall_inc;
  logic [31:0] points;
  logic [15:0] width, height, disp_num;
  logic        wr;
  logic [7:0]  wr_addr, rd_addr;
  logic [31:0] wr_data, rd_data;
  logic [23:0] wr_data_hi_unused;    // no register here holds more than 8 bits
  assign wr_data_hi_unused = wr_data[31:8];

  elas_ctrl #(.CoreId(elas_regmap_pkg::ID_DENSE), .MaxWidth(MaxWidth), .MaxHeight(MaxHeight),
              .NumDisp(NumDisp), .Window(DenseWindow), .ParamA(MaxGridCols), .ParamB(MaxPlaneRadius)) u_ctrl (
    .clk_i, .rst_ni, .s_axi_awaddr, .s_axi_awvalid, .s_axi_awready, .s_axi_wdata, .s_axi_wstrb,
    .s_axi_wvalid, .s_axi_wready, .s_axi_bresp, .s_axi_bvalid, .s_axi_bready, .s_axi_araddr,
    .s_axi_arvalid, .s_axi_arready, .s_axi_rdata, .s_axi_rresp, .s_axi_rvalid, .s_axi_rready, .irq_o,
    .rst_core_no(rst_core_n), .reg_wr_o(wr), .reg_addr_o(wr_addr), .reg_wdata_o(wr_data),
    .reg_raddr_o(rd_addr), .reg_rdata_i(rd_data),
    .width_o(width), .height_o(height), .disp_num_o(disp_num),
    .start_o(start), .busy_i(busy), .done_i(done), .err_config_i(err_config), .err_short_i(err_short),
    .err_long_i(err_long), .err_short_grid_i(err_short_grid), .err_long_grid_i(err_long_grid),
    .cnt_clear_i(cnt_clear), .cycle_inc_i(cycle_inc), .in_stall_inc_i(in_stall_inc),
    .out_stall_inc_i(out_stall_inc), .points_i(points));

  // ---- dense registers (0x080 ..) ----------------------------------------------
  logic [7:0]  grid_size_q, radius_q, pen_out_q, lr_thresh_q;
  logic        lr_en_q, subpixel_en_q;
  logic [7:0]  median_q;
  logic [63:0] pen_q;

  always_ff @(posedge clk_i) begin
    if (!rst_core_n) begin
      grid_size_q <= 8'd8;
      radius_q    <= 8'd4;
      lr_en_q     <= 1'b1;
      lr_thresh_q <= '0;
      subpixel_en_q <= 1'b1;
      median_q    <= 8'd3;
      pen_out_q   <= reward(0);
      for (int i = 0; i < 8; i++) pen_q[8*i +: 8] <= reward(0) - reward(i);
    end else if (wr) begin
      case (wr_addr)
        8'(elas_regmap_pkg::REG_GRID_SIZE):    grid_size_q <= wr_data[7:0];
        8'(elas_regmap_pkg::REG_PLANE_RADIUS): radius_q    <= wr_data[7:0];
        8'(elas_regmap_pkg::REG_PEN_OUT):      pen_out_q   <= wr_data[7:0];
        8'(elas_regmap_pkg::REG_LR_EN):        lr_en_q     <= wr_data[0];
        8'(elas_regmap_pkg::REG_LR_THRESH):    lr_thresh_q <= wr_data[7:0];
        8'(elas_regmap_pkg::REG_SUBPIXEL_EN):  subpixel_en_q <= wr_data[0];
        8'(elas_regmap_pkg::REG_MEDIAN):       median_q    <= wr_data[7:0];
        default: ;
      endcase
      for (int i = 0; i < 8; i++)
        if (wr_addr == 8'(elas_regmap_pkg::REG_PEN0 + 4 * i)) pen_q[8*i +: 8] <= wr_data[7:0];
    end
  end

  always_comb begin
    rd_data = '0;
    case (rd_addr)
      8'(elas_regmap_pkg::REG_GRID_SIZE):    rd_data = 32'(grid_size_q);
      8'(elas_regmap_pkg::REG_PLANE_RADIUS): rd_data = 32'(radius_q);
      8'(elas_regmap_pkg::REG_PEN_OUT):      rd_data = 32'(pen_out_q);
      8'(elas_regmap_pkg::REG_LR_EN):        rd_data = 32'(lr_en_q);
      8'(elas_regmap_pkg::REG_LR_THRESH):    rd_data = 32'(lr_thresh_q);
      8'(elas_regmap_pkg::REG_SUBPIXEL_EN):  rd_data = 32'(subpixel_en_q);
      8'(elas_regmap_pkg::REG_MEDIAN):       rd_data = 32'(median_q);
      default: begin
        for (int i = 0; i < 8; i++)
          if (rd_addr == 8'(elas_regmap_pkg::REG_PEN0 + 4 * i)) rd_data = 32'(pen_q[8*i +: 8]);
      end
    endcase
  end

  // ---- core --------------------------------------------------------------------
  dense_core #(.MaxWidth(MaxWidth), .MaxHeight(MaxHeight), .NumDisp(NumDisp), .DenseWindow(DenseWindow),
               .MaxGridCols(MaxGridCols), .MaxPlaneRadius(MaxPlaneRadius), .LutLanes(LutLanes)) u_core (
    .clk_i, .rst_ni(rst_core_n),
    .start_i(start), .width_i(width), .height_i(height), .disp_num_i(disp_num),
    .grid_size_i(grid_size_q), .plane_radius_i(radius_q), .pen_i(pen_q), .pen_out_i(pen_out_q),
    .lr_en_i(lr_en_q), .lr_thresh_i(lr_thresh_q), .subpixel_en_i(subpixel_en_q), .median_i(median_q),
    .s_axis_pix_tvalid, .s_axis_pix_tready, .s_axis_pix_tdata, .s_axis_pix_tlast,
    .s_axis_grid_tvalid, .s_axis_grid_tready, .s_axis_grid_tdata, .s_axis_grid_tlast,
    .m_axis_disp_tvalid, .m_axis_disp_tready, .m_axis_disp_tdata, .m_axis_disp_tlast,
    .busy_o(busy), .done_o(done), .err_config_o(err_config), .err_short_o(err_short), .err_long_o(err_long),
    .err_short_grid_o(err_short_grid), .err_long_grid_o(err_long_grid),
    .cnt_clear_o(cnt_clear), .cycle_inc_o(cycle_inc), .in_stall_inc_o(in_stall_inc),
    .out_stall_inc_o(out_stall_inc), .points_o(points)
  );

  // AXI4-Stream rules at the ports: the output is the core's promise, the
  // inputs the DMAs'. A core reset (rst_ni or CTRL.SOFT_RESET) ends every
  // transfer, so all checks pause while it lasts; the inputs' also while
  // the core is idle, because the driver's recovery resets DMAs that may
  // still present a beat (docs/driver.md) and an idle core uses none.
  `ELAS_ASSERT_AXIS(a_pix_in, s_axis_pix_tvalid, s_axis_pix_tready, {s_axis_pix_tlast, s_axis_pix_tdata}, clk_i,
                    rst_core_n && busy)
  `ELAS_ASSERT_AXIS(a_grid_in, s_axis_grid_tvalid, s_axis_grid_tready, {s_axis_grid_tlast, s_axis_grid_tdata},
                    clk_i, rst_core_n && busy)
  `ELAS_ASSERT_AXIS(a_disp_out, m_axis_disp_tvalid, m_axis_disp_tready, {m_axis_disp_tlast, m_axis_disp_tdata},
                    clk_i, rst_core_n)
endmodule
