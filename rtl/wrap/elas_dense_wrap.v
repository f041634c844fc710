// elas_dense_wrap: the Verilog-2001 top of elas_dense for Vivado IP
// integrator (a module reference needs a Verilog or VHDL top, UG994). It
// passes every parameter and port through to the SystemVerilog core and
// carries the X_INTERFACE_INFO / X_INTERFACE_PARAMETER attributes from
// which IP integrator infers s_axi (AXI4-Lite, 8 address bits), s_axis_pix,
// s_axis_grid and m_axis_disp (AXI4-Stream), the clock (FREQ_HZ is the
// default target; the block design sets the real one on the pin), the
// active-low reset and the level-high interrupt.
// The only addition is m_axis_disp_tkeep, all ones (every output beat is a
// whole 16-bit word), so the DMA's S2MM TKEEP input is driven explicitly.
// The parameter list must equal elas_dense's (ctest hw.wrap_ports checks it;
// lint with -Wall catches a missing port).
module elas_dense_wrap #(
  parameter integer MaxWidth       = 2048,
  parameter integer MaxHeight      = 2047,
  parameter integer NumDisp        = 128,
  parameter integer DenseWindow    = 5,
  parameter integer MaxGridCols    = MaxWidth / 4,
  parameter integer MaxPlaneRadius = 7,
  parameter integer LutLanes       = 0
) (
  (* X_INTERFACE_INFO = "xilinx.com:signal:clock:1.0 clk_i CLK" *)
  (* X_INTERFACE_PARAMETER = "XIL_INTERFACENAME clk_i, ASSOCIATED_BUSIF s_axi:s_axis_pix:s_axis_grid:m_axis_disp, ASSOCIATED_RESET rst_ni, FREQ_HZ 200000000" *)
  input  wire        clk_i,
  (* X_INTERFACE_INFO = "xilinx.com:signal:reset:1.0 rst_ni RST" *)
  (* X_INTERFACE_PARAMETER = "XIL_INTERFACENAME rst_ni, POLARITY ACTIVE_LOW" *)
  input  wire        rst_ni,

  (* X_INTERFACE_INFO = "xilinx.com:interface:aximm:1.0 s_axi AWADDR" *)
  (* X_INTERFACE_PARAMETER = "XIL_INTERFACENAME s_axi, PROTOCOL AXI4LITE, DATA_WIDTH 32, ADDR_WIDTH 8" *)
  input  wire [7:0]  s_axi_awaddr,
  (* X_INTERFACE_INFO = "xilinx.com:interface:aximm:1.0 s_axi AWVALID" *)
  input  wire        s_axi_awvalid,
  (* X_INTERFACE_INFO = "xilinx.com:interface:aximm:1.0 s_axi AWREADY" *)
  output wire        s_axi_awready,
  (* X_INTERFACE_INFO = "xilinx.com:interface:aximm:1.0 s_axi WDATA" *)
  input  wire [31:0] s_axi_wdata,
  (* X_INTERFACE_INFO = "xilinx.com:interface:aximm:1.0 s_axi WSTRB" *)
  input  wire [3:0]  s_axi_wstrb,
  (* X_INTERFACE_INFO = "xilinx.com:interface:aximm:1.0 s_axi WVALID" *)
  input  wire        s_axi_wvalid,
  (* X_INTERFACE_INFO = "xilinx.com:interface:aximm:1.0 s_axi WREADY" *)
  output wire        s_axi_wready,
  (* X_INTERFACE_INFO = "xilinx.com:interface:aximm:1.0 s_axi BRESP" *)
  output wire [1:0]  s_axi_bresp,
  (* X_INTERFACE_INFO = "xilinx.com:interface:aximm:1.0 s_axi BVALID" *)
  output wire        s_axi_bvalid,
  (* X_INTERFACE_INFO = "xilinx.com:interface:aximm:1.0 s_axi BREADY" *)
  input  wire        s_axi_bready,
  (* X_INTERFACE_INFO = "xilinx.com:interface:aximm:1.0 s_axi ARADDR" *)
  input  wire [7:0]  s_axi_araddr,
  (* X_INTERFACE_INFO = "xilinx.com:interface:aximm:1.0 s_axi ARVALID" *)
  input  wire        s_axi_arvalid,
  (* X_INTERFACE_INFO = "xilinx.com:interface:aximm:1.0 s_axi ARREADY" *)
  output wire        s_axi_arready,
  (* X_INTERFACE_INFO = "xilinx.com:interface:aximm:1.0 s_axi RDATA" *)
  output wire [31:0] s_axi_rdata,
  (* X_INTERFACE_INFO = "xilinx.com:interface:aximm:1.0 s_axi RRESP" *)
  output wire [1:0]  s_axi_rresp,
  (* X_INTERFACE_INFO = "xilinx.com:interface:aximm:1.0 s_axi RVALID" *)
  output wire        s_axi_rvalid,
  (* X_INTERFACE_INFO = "xilinx.com:interface:aximm:1.0 s_axi RREADY" *)
  input  wire        s_axi_rready,

  (* X_INTERFACE_INFO = "xilinx.com:interface:axis:1.0 s_axis_pix TVALID" *)
  input  wire        s_axis_pix_tvalid,
  (* X_INTERFACE_INFO = "xilinx.com:interface:axis:1.0 s_axis_pix TREADY" *)
  output wire        s_axis_pix_tready,
  (* X_INTERFACE_INFO = "xilinx.com:interface:axis:1.0 s_axis_pix TDATA" *)
  input  wire [31:0] s_axis_pix_tdata,
  (* X_INTERFACE_INFO = "xilinx.com:interface:axis:1.0 s_axis_pix TLAST" *)
  input  wire        s_axis_pix_tlast,

  (* X_INTERFACE_INFO = "xilinx.com:interface:axis:1.0 s_axis_grid TVALID" *)
  input  wire        s_axis_grid_tvalid,
  (* X_INTERFACE_INFO = "xilinx.com:interface:axis:1.0 s_axis_grid TREADY" *)
  output wire        s_axis_grid_tready,
  (* X_INTERFACE_INFO = "xilinx.com:interface:axis:1.0 s_axis_grid TDATA" *)
  input  wire [63:0] s_axis_grid_tdata,
  (* X_INTERFACE_INFO = "xilinx.com:interface:axis:1.0 s_axis_grid TLAST" *)
  input  wire        s_axis_grid_tlast,

  (* X_INTERFACE_INFO = "xilinx.com:interface:axis:1.0 m_axis_disp TVALID" *)
  output wire        m_axis_disp_tvalid,
  (* X_INTERFACE_INFO = "xilinx.com:interface:axis:1.0 m_axis_disp TREADY" *)
  input  wire        m_axis_disp_tready,
  (* X_INTERFACE_INFO = "xilinx.com:interface:axis:1.0 m_axis_disp TDATA" *)
  output wire [15:0] m_axis_disp_tdata,
  (* X_INTERFACE_INFO = "xilinx.com:interface:axis:1.0 m_axis_disp TKEEP" *)
  output wire [1:0]  m_axis_disp_tkeep,
  (* X_INTERFACE_INFO = "xilinx.com:interface:axis:1.0 m_axis_disp TLAST" *)
  output wire        m_axis_disp_tlast,

  (* X_INTERFACE_INFO = "xilinx.com:signal:interrupt:1.0 irq_o INTERRUPT" *)
  (* X_INTERFACE_PARAMETER = "XIL_INTERFACENAME irq_o, SENSITIVITY LEVEL_HIGH" *)
  output wire        irq_o
);
  assign m_axis_disp_tkeep = 2'b11;

  elas_dense #(
    .MaxWidth(MaxWidth), .MaxHeight(MaxHeight), .NumDisp(NumDisp), .DenseWindow(DenseWindow),
    .MaxGridCols(MaxGridCols), .MaxPlaneRadius(MaxPlaneRadius), .LutLanes(LutLanes)
  ) u_core (
    .clk_i(clk_i), .rst_ni(rst_ni),
    .s_axi_awaddr(s_axi_awaddr), .s_axi_awvalid(s_axi_awvalid), .s_axi_awready(s_axi_awready),
    .s_axi_wdata(s_axi_wdata), .s_axi_wstrb(s_axi_wstrb), .s_axi_wvalid(s_axi_wvalid),
    .s_axi_wready(s_axi_wready), .s_axi_bresp(s_axi_bresp), .s_axi_bvalid(s_axi_bvalid),
    .s_axi_bready(s_axi_bready), .s_axi_araddr(s_axi_araddr), .s_axi_arvalid(s_axi_arvalid),
    .s_axi_arready(s_axi_arready), .s_axi_rdata(s_axi_rdata), .s_axi_rresp(s_axi_rresp),
    .s_axi_rvalid(s_axi_rvalid), .s_axi_rready(s_axi_rready),
    .s_axis_pix_tvalid(s_axis_pix_tvalid), .s_axis_pix_tready(s_axis_pix_tready),
    .s_axis_pix_tdata(s_axis_pix_tdata), .s_axis_pix_tlast(s_axis_pix_tlast),
    .s_axis_grid_tvalid(s_axis_grid_tvalid), .s_axis_grid_tready(s_axis_grid_tready),
    .s_axis_grid_tdata(s_axis_grid_tdata), .s_axis_grid_tlast(s_axis_grid_tlast),
    .m_axis_disp_tvalid(m_axis_disp_tvalid), .m_axis_disp_tready(m_axis_disp_tready),
    .m_axis_disp_tdata(m_axis_disp_tdata), .m_axis_disp_tlast(m_axis_disp_tlast),
    .irq_o(irq_o)
  );
endmodule
