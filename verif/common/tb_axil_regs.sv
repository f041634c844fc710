// Test wrapper: axil_slave with four read/write registers at 0x00..0x0C, a
// read-only constant at 0x10 and a read counter at 0x14 (reads have an
// effect at the rd_o edge).
module tb_axil_regs (
  input  logic        clk_i,
  input  logic        rst_ni,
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
  input  logic        s_axi_rready
);
  logic        wr, rd;
  logic [7:0]  wr_addr, rd_addr;
  logic [31:0] wr_data, rd_data;
  logic [3:0]  strb_unused;
  logic [31:0] regs_q [0:3];
  logic [31:0] reads_q;

  axil_slave #(.AddrWidth(8)) u_axil (
    .clk_i, .rst_ni, .s_axi_awaddr, .s_axi_awvalid, .s_axi_awready, .s_axi_wdata, .s_axi_wstrb,
    .s_axi_wvalid, .s_axi_wready, .s_axi_bresp, .s_axi_bvalid, .s_axi_bready, .s_axi_araddr,
    .s_axi_arvalid, .s_axi_arready, .s_axi_rdata, .s_axi_rresp, .s_axi_rvalid, .s_axi_rready,
    .wr_o(wr), .wr_addr_o(wr_addr), .wr_data_o(wr_data), .wr_strb_o(strb_unused),
    .rd_o(rd), .rd_addr_o(rd_addr), .rd_data_i(rd_data));

  always_ff @(posedge clk_i) begin
    if (!rst_ni) begin
      for (int i = 0; i < 4; i++) regs_q[i] <= '0;
      reads_q <= '0;
    end else begin
      if (wr && wr_addr < 8'h10) regs_q[wr_addr[3:2]] <= wr_data;
      if (rd) reads_q <= reads_q + 1;
    end
  end

  always_comb begin
    rd_data = '0;
    if (rd_addr < 8'h10) rd_data = regs_q[rd_addr[3:2]];
    else if (rd_addr == 8'h10) rd_data = 32'hC0DE0001;
    else if (rd_addr == 8'h14) rd_data = reads_q;
  end
endmodule
