# Constraints of the ZC706 block design (scripts/vivado/block_design.tcl).
#
# What is constrained elsewhere, and why nothing more is needed here:
# - The only clock is the PS7's FCLK_CLK0; the processing_system7 IP writes
#   its create_clock itself (from PCW_FPGA0_PERIPHERAL_FREQMHZ), so the cores,
#   DMAs and interconnects are timed at the frequency the PS really produces.
# - One clock domain: no clock crossings, hence no set_clock_groups, no
#   set_max_delay -datapath_only, no false paths.
# - The reset comes from proc_sys_reset (synchronised to FCLK_CLK0); the
#   cores reset synchronously.
# - No PL I/O pins: DDR and MIO (FIXED_IO) are PS pins placed by the PS7 IP,
#   so there are no PACKAGE_PIN / IOSTANDARD lines and no I/O delays.
# Out-of-context synthesis of one core uses constraints/elas_ooc.xdc.

# A compressed bitstream loads faster (FSBL or the FPGA manager) and is
# smaller in BOOT.BIN; it changes nothing in the design.
set_property BITSTREAM.GENERAL.COMPRESS TRUE [current_design]
