# Out-of-context timing constraint for synthesizing one accelerator top
# (elas_support or elas_dense) on its own in Vivado: the issues' 200 MHz
# target on the XC7Z045-2. In the block design the clock comes from the PS7's
# FCLK_CLK0, whose constraint Vivado generates.
create_clock -period 5.000 -name clk [get_ports clk_i]
