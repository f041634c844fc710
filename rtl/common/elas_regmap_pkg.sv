// AXI4-Lite register map of both accelerators: the one place it is written.
// The C++ header elas/regmap_generated.hpp is generated from this file at
// build time (cmake/gen_regmap.cmake), so the driver and the RTL cannot
// disagree. Keep each constant on one line: `localparam int unsigned NAME = 'hVALUE;`.
// docs/registers.md explains the semantics.
// Each core uses only part of the map (waived in rtl/lint_waivers.vlt).
package elas_regmap_pkg;

  // ---- common block (both cores) -------------------------------------
  localparam int unsigned REG_ID          = 'h000;  // RO: core identifier
  localparam int unsigned REG_VERSION     = 'h004;  // RO: major [31:16], minor [15:8], patch [7:0]
  localparam int unsigned REG_MAX_WIDTH   = 'h008;  // RO: synthesis MaxWidth
  localparam int unsigned REG_MAX_HEIGHT  = 'h00C;  // RO: synthesis MaxHeight
  localparam int unsigned REG_NUM_DISP    = 'h010;  // RO: synthesis NumDisp (D)
  localparam int unsigned REG_WINDOW      = 'h014;  // RO: census window (Ws or Wd)
  localparam int unsigned REG_PARAM_A     = 'h018;  // RO: support: InconWin; dense: MaxGridCols
  localparam int unsigned REG_PARAM_B     = 'h01C;  // RO: support: RedunDistMax; dense: MaxPlaneRadius
  localparam int unsigned REG_CTRL        = 'h020;  // bit 0 START (queued one deep), bit 1 SOFT_RESET
  localparam int unsigned REG_STATUS      = 'h024;  // bit 0 BUSY (RO), bits 1.. W1C (see STATUS_*)
  localparam int unsigned REG_IRQ_EN      = 'h028;  // mask over STATUS bits; irq = |(STATUS & IRQ_EN)
  localparam int unsigned REG_WIDTH       = 'h02C;  // frame width W
  localparam int unsigned REG_HEIGHT      = 'h030;  // frame height H
  localparam int unsigned REG_DISP_NUM    = 'h034;  // DISP_NUM, 16..D
  localparam int unsigned REG_CYCLES      = 'h038;  // RO: cycles of the last frame (START to last output beat)
  localparam int unsigned REG_IN_STALLS   = 'h03C;  // RO: cycles the core waited for input during the last frame
  localparam int unsigned REG_OUT_STALLS  = 'h040;  // RO: cycles an output beat waited for TREADY, last frame
  localparam int unsigned REG_FRAMES      = 'h044;  // RO: frames completed since reset
  localparam int unsigned REG_POINTS      = 'h048;  // RO: support: records of the last frame; dense: valid pixels

  // ---- support accelerator (elas_support) ----------------------------
  localparam int unsigned REG_MIN_CANDIDATES = 'h080;
  localparam int unsigned REG_M2_EXCL        = 'h084;
  localparam int unsigned REG_RATIO          = 'h088;  // 0 = shift-sum test
  localparam int unsigned REG_INCON_THRESH   = 'h08C;
  localparam int unsigned REG_MIN_SUPPORT    = 'h090;
  localparam int unsigned REG_REDUN_DIST     = 'h094;  // 0 = off
  localparam int unsigned REG_REDUN_THRESH   = 'h098;
  localparam int unsigned REG_SUPPORT_LR_EN     = 'h09C;  // bit 0: support left-right check
  localparam int unsigned REG_SUPPORT_LR_THRESH = 'h0A0;

  // ---- dense accelerator (elas_dense) --------------------------------
  localparam int unsigned REG_GRID_SIZE      = 'h080;
  localparam int unsigned REG_PLANE_RADIUS   = 'h084;
  localparam int unsigned REG_PEN_OUT        = 'h088;
  localparam int unsigned REG_LR_EN          = 'h08C;
  localparam int unsigned REG_LR_THRESH      = 'h090;
  localparam int unsigned REG_SUBPIXEL_EN    = 'h094;  // bit 0: parabola sub-pixel offset
  localparam int unsigned REG_MEDIAN         = 'h098;  // 0 = off, 3 = 3x3 median of the output
  localparam int unsigned REG_PEN0           = 'h0A0;  // PEN[i] at REG_PEN0 + 4 i, i = 0..7

  // ---- values ----------------------------------------------------------
  localparam int unsigned ID_SUPPORT         = 'h454C5355;  // "ELSU"
  localparam int unsigned ID_DENSE           = 'h454C4445;  // "ELDE"
  localparam int unsigned VERSION            = 'h00010000;  // 1.0.0
  localparam int unsigned CTRL_START         = 'h00000001;
  localparam int unsigned CTRL_SOFT_RESET    = 'h00000002;  // reset everything but the AXI-Lite front end
  localparam int unsigned STATUS_BUSY        = 'h00000001;
  localparam int unsigned STATUS_DONE        = 'h00000002;
  localparam int unsigned STATUS_ERR_CONFIG  = 'h00000004;
  localparam int unsigned STATUS_ERR_SHORT   = 'h00000008;  // pixel stream ended early
  localparam int unsigned STATUS_ERR_LONG    = 'h00000010;  // pixel stream had no TLAST on its last beat
  localparam int unsigned STATUS_ERR_SHORT_GRID = 'h00000020;  // dense only
  localparam int unsigned STATUS_ERR_LONG_GRID  = 'h00000040;  // dense only
  localparam int unsigned STATUS_W1C_MASK    = 'h0000007E;

endpackage
