// axil_slave: AXI4-Lite slave front end that turns the five AXI channels
// into a simple register bus, so a core only writes its register decode.
// One transaction at a time per direction; responses are always OKAY;
// WSTRB is passed on (the cores use full 32-bit words only).
//
// Parameters: AddrWidth — byte address bits decoded (e.g. 8: 256 bytes).
// Register bus (all in the clk_i domain):
//   wr_o      — one-cycle write strobe with wr_addr_o (word aligned),
//               wr_data_o, wr_strb_o; the core updates its register at the
//               same rising edge;
//   rd_o      — one-cycle read strobe with rd_addr_o; the core drives
//               rd_data_i combinationally from rd_addr_o in that cycle (it
//               is registered here), so a read may have side effects at
//               that edge.
// AXI timing: AWREADY/WREADY together once both AW and W are valid and no
// B response is pending; BVALID one cycle later. ARREADY when no R response
// is pending; RVALID one cycle later.
`include "elas_assert.svh"

module axil_slave #(
  parameter int unsigned AddrWidth = 8
) (
  input  logic                 clk_i,
  input  logic                 rst_ni,
  input  logic [AddrWidth-1:0] s_axi_awaddr,
  input  logic                 s_axi_awvalid,
  output logic                 s_axi_awready,
  input  logic [31:0]          s_axi_wdata,
  input  logic [3:0]           s_axi_wstrb,
  input  logic                 s_axi_wvalid,
  output logic                 s_axi_wready,
  output logic [1:0]           s_axi_bresp,
  output logic                 s_axi_bvalid,
  input  logic                 s_axi_bready,
  input  logic [AddrWidth-1:0] s_axi_araddr,
  input  logic                 s_axi_arvalid,
  output logic                 s_axi_arready,
  output logic [31:0]          s_axi_rdata,
  output logic [1:0]           s_axi_rresp,
  output logic                 s_axi_rvalid,
  input  logic                 s_axi_rready,
  output logic                 wr_o,
  output logic [AddrWidth-1:0] wr_addr_o,
  output logic [31:0]          wr_data_o,
  output logic [3:0]           wr_strb_o,
  output logic                 rd_o,
  output logic [AddrWidth-1:0] rd_addr_o,
  input  logic [31:0]          rd_data_i
);
  logic        bvalid_q, rvalid_q;
  logic [31:0] rdata_q;
  logic [3:0]  lsb_unused;  // byte offset within the word

  assign lsb_unused = {s_axi_awaddr[1:0], s_axi_araddr[1:0]};

  assign wr_o          = s_axi_awvalid && s_axi_wvalid && !bvalid_q;
  assign s_axi_awready = wr_o;
  assign s_axi_wready  = wr_o;
  assign wr_addr_o     = {s_axi_awaddr[AddrWidth-1:2], 2'b00};
  assign wr_data_o     = s_axi_wdata;
  assign wr_strb_o     = s_axi_wstrb;
  assign s_axi_bvalid  = bvalid_q;
  assign s_axi_bresp   = 2'b00;

  assign rd_o          = s_axi_arvalid && !rvalid_q;
  assign s_axi_arready = rd_o;
  assign rd_addr_o     = {s_axi_araddr[AddrWidth-1:2], 2'b00};
  assign s_axi_rvalid  = rvalid_q;
  assign s_axi_rdata   = rdata_q;
  assign s_axi_rresp   = 2'b00;

  always_ff @(posedge clk_i) begin
    if (!rst_ni) begin
      bvalid_q <= 1'b0;
      rvalid_q <= 1'b0;
    end else begin
      if (wr_o) bvalid_q <= 1'b1;
      else if (s_axi_bready) bvalid_q <= 1'b0;
      if (rd_o) rvalid_q <= 1'b1;
      else if (s_axi_rready) rvalid_q <= 1'b0;
    end
  end

  always_ff @(posedge clk_i) begin
    if (rd_o) rdata_q <= rd_data_i;
  end

  // AXI4-Lite: B and R held and stable until taken (the responses are
  // this block's); AW, W, AR held until taken (the master's).
  `ELAS_ASSERT_AXIS(a_b, s_axi_bvalid, s_axi_bready, s_axi_bresp)
  `ELAS_ASSERT_AXIS(a_r, s_axi_rvalid, s_axi_rready, {s_axi_rresp, s_axi_rdata})
  `ELAS_ASSERT_AXIS(a_aw, s_axi_awvalid, s_axi_awready, s_axi_awaddr)
  `ELAS_ASSERT_AXIS(a_w, s_axi_wvalid, s_axi_wready, {s_axi_wstrb, s_axi_wdata})
  `ELAS_ASSERT_AXIS(a_ar, s_axi_arvalid, s_axi_arready, s_axi_araddr)
endmodule
