# The project and the block design elas_bd (docs/hardware.md has the
# picture): processing_system7 (ZC706 board preset, or the IP's own ZC706
# preset without board files), FCLK_CLK0 at the target clock for the whole
# PL, M_AXI_GP0 -> AXI Interconnect -> every core and DMA register window,
# per pair k the support DMA on S_AXI_HP(2k) and the dense and grid DMAs on
# S_AXI_HP(2k+1) (each through an AXI Interconnect), every interrupt into
# IRQ_F2P through one xlconcat in the order of elas_hw::interrupts, one
# proc_sys_reset. Cell names, addresses and IRQ order come from
# scripts/hw/elas_hw.tcl. Plain Tcl 8.5.

proc elas_viv::board_part {p} {
  set b [dict get $p board]
  if {$b eq "none"} { return "" }
  if {$b eq "auto"} {
    set parts [get_board_parts -quiet -latest_file_version *zc706*]
    if {[llength $parts] == 0} {
      log "no ZC706 board part installed: using the processing_system7 preset ZC706 instead"
      return ""
    }
    return [lindex [lsort -dictionary $parts] end]
  }
  if {[llength [get_board_parts -quiet $b]] == 0} { error "option -board: board part '$b' is not installed" }
  return $b
}

proc elas_viv::make_project {p} {
  set dir [file join [dict get $p out] project]
  create_project elas_zc706 $dir -part [dict get $p part] -force
  set bp [board_part $p]
  dict set ::elas_viv::state board_part $bp
  if {$bp ne ""} {
    set_property board_part $bp [current_project]
    log "board part $bp"
  }
  set_property target_language Verilog [current_project]
  set srcs [all_sources]
  add_files -norecurse -fileset sources_1 [concat [lindex $srcs 0] [lindex $srcs 1]]
  set_property include_dirs [include_dir] [current_fileset]
  add_files -norecurse -fileset constrs_1 [file join $elas_hw::root constraints elas_bd.xdc]
  update_compile_order -fileset sources_1
}

# connect_bd_net of "cell/pin" names; the first is the driver.
proc elas_viv::net {args} {
  set pins {}
  foreach a $args { lappend pins [get_bd_pins $a] }
  connect_bd_net {*}$pins
}
proc elas_viv::intf {a b} {
  connect_bd_intf_net [get_bd_intf_pins $a] [get_bd_intf_pins $b]
}

proc elas_viv::dma_config {kind} {
  set c [list CONFIG.c_include_sg 0 CONFIG.c_sg_length_width 26 CONFIG.c_addr_width 32 \
              CONFIG.c_include_mm2s 1 CONFIG.c_m_axi_mm2s_data_width 64 CONFIG.c_mm2s_burst_size 16 \
              CONFIG.c_include_mm2s_dre 0]
  switch -- $kind {
    dma_support { set mm2s 32; set s2mm 32 }
    dma_dense   { set mm2s 32; set s2mm 16 }
    dma_grid    { set mm2s 64; set s2mm 0 }
    default     { error "unknown DMA kind $kind" }
  }
  lappend c CONFIG.c_m_axis_mm2s_tdata_width $mm2s
  if {$s2mm} {
    lappend c CONFIG.c_include_s2mm 1 CONFIG.c_s_axis_s2mm_tdata_width $s2mm \
              CONFIG.c_m_axi_s2mm_data_width 64 CONFIG.c_s2mm_burst_size 16 CONFIG.c_include_s2mm_dre 0
  } else {
    lappend c CONFIG.c_include_s2mm 0
  }
  return $c
}

proc elas_viv::create_block_design {p} {
  set pairs [dict get $p pairs]
  set devs [elas_hw::devices $pairs]
  set hps {}
  foreach d $devs { if {[dict get $d hp] >= 0 && [lsearch -exact $hps [dict get $d hp]] < 0} { lappend hps [dict get $d hp] } }
  create_bd_design elas_bd

  # ---- processing system ----------------------------------------------------
  set ps7 [create_bd_cell -type ip -vlnv [ipdef processing_system7] ps7]
  if {[dict get $::elas_viv::state board_part] ne ""} {
    apply_bd_automation -rule xilinx.com:bd_rule:processing_system7 \
      -config {make_external "FIXED_IO, DDR" apply_board_preset "1" Master "Disable" Slave "Disable"} $ps7
  } else {
    # The IP's built-in ZC706 preset: the DDR3 and MIO settings of the board.
    set_property CONFIG.preset ZC706 $ps7
    create_bd_intf_port -mode Master -vlnv xilinx.com:interface:ddrx_rtl:1.0 DDR
    create_bd_intf_port -mode Master -vlnv xilinx.com:display_processing_system7:fixedio_rtl:1.0 FIXED_IO
    connect_bd_intf_net [get_bd_intf_ports DDR] [get_bd_intf_pins ps7/DDR]
    connect_bd_intf_net [get_bd_intf_ports FIXED_IO] [get_bd_intf_pins ps7/FIXED_IO]
  }
  set cfg [list CONFIG.PCW_FPGA0_PERIPHERAL_FREQMHZ [dict get $p clock_mhz] CONFIG.PCW_EN_CLK0_PORT 1 \
                CONFIG.PCW_EN_RST0_PORT 1 CONFIG.PCW_USE_M_AXI_GP0 1 \
                CONFIG.PCW_USE_FABRIC_INTERRUPT 1 CONFIG.PCW_IRQ_F2P_INTR 1]
  foreach n $hps { lappend cfg CONFIG.PCW_USE_S_AXI_HP$n 1 CONFIG.PCW_S_AXI_HP${n}_DATA_WIDTH 64 }
  set_property -dict $cfg $ps7
  # FCLK_CLK0 is an integer division of the IO PLL: report what the PS makes.
  set freq_hz [get_property CONFIG.FREQ_HZ [get_bd_pins ps7/FCLK_CLK0]]
  dict set ::elas_viv::state fclk_hz $freq_hz
  log "FCLK_CLK0 requested [dict get $p clock_mhz] MHz, the PS7 makes $freq_hz Hz"
  if {abs($freq_hz - [elas_hw::clock_hz $p]) > 0.01 * [elas_hw::clock_hz $p]} {
    log "WARNING: FCLK_CLK0 differs from the requested clock by more than 1 %"
  }

  # ---- reset, interconnects -------------------------------------------------
  create_bd_cell -type ip -vlnv [ipdef proc_sys_reset] elas_rst
  set ctrl_ic [create_bd_cell -type ip -vlnv [ipdef axi_interconnect] elas_ctrl_ic]
  set_property -dict [list CONFIG.NUM_SI 1 CONFIG.NUM_MI [llength $devs]] $ctrl_ic
  foreach n $hps {
    set masters 0
    foreach d $devs {
      if {[dict get $d hp] == $n} { incr masters [expr {[dict get $d kind] eq "dma_grid" ? 1 : 2}] }
    }
    set ic [create_bd_cell -type ip -vlnv [ipdef axi_interconnect] elas_hp${n}_ic]
    set_property -dict [list CONFIG.NUM_SI $masters CONFIG.NUM_MI 1] $ic
  }

  # ---- cores and DMAs --------------------------------------------------------
  foreach d $devs {
    set name [dict get $d name]
    switch -- [dict get $d kind] {
      support_core - dense_core {
        set kind [expr {[dict get $d kind] eq "support_core" ? "support" : "dense"}]
        set cell [create_bd_cell -type module -reference elas_${kind}_wrap $name]
        set cfg {}
        foreach {k v} [elas_hw::core_params $p $kind] { lappend cfg CONFIG.$k $v }
        set_property -dict $cfg $cell
        set_property CONFIG.FREQ_HZ $freq_hz [get_bd_pins $name/clk_i]
      }
      default {
        set cell [create_bd_cell -type ip -vlnv [ipdef axi_dma] $name]
        set_property -dict [dma_config [dict get $d kind]] $cell
      }
    }
  }

  # ---- clock and reset nets ---------------------------------------------------
  set clk [list ps7/FCLK_CLK0 ps7/M_AXI_GP0_ACLK elas_rst/slowest_sync_clk \
                elas_ctrl_ic/ACLK elas_ctrl_ic/S00_ACLK]
  set rstn [list elas_rst/peripheral_aresetn elas_ctrl_ic/S00_ARESETN]
  set ic_rstn [list elas_rst/interconnect_aresetn elas_ctrl_ic/ARESETN]
  for {set m 0} {$m < [llength $devs]} {incr m} {
    lappend clk [format elas_ctrl_ic/M%02d_ACLK $m]
    lappend rstn [format elas_ctrl_ic/M%02d_ARESETN $m]
  }
  foreach n $hps {
    lappend clk ps7/S_AXI_HP${n}_ACLK elas_hp${n}_ic/ACLK elas_hp${n}_ic/M00_ACLK
    lappend ic_rstn elas_hp${n}_ic/ARESETN
    lappend rstn elas_hp${n}_ic/M00_ARESETN
  }
  foreach d $devs {
    set name [dict get $d name]
    switch -- [dict get $d kind] {
      support_core - dense_core { lappend clk $name/clk_i; lappend rstn $name/rst_ni }
      dma_grid    { lappend clk $name/s_axi_lite_aclk $name/m_axi_mm2s_aclk; lappend rstn $name/axi_resetn }
      default     { lappend clk $name/s_axi_lite_aclk $name/m_axi_mm2s_aclk $name/m_axi_s2mm_aclk; lappend rstn $name/axi_resetn }
    }
  }
  net ps7/FCLK_RESET0_N elas_rst/ext_reset_in

  # ---- control: GP0 -> every register window ---------------------------------
  intf ps7/M_AXI_GP0 elas_ctrl_ic/S00_AXI
  set m 0
  foreach d $devs {
    set name [dict get $d name]
    set slave [expr {[string match *_core [dict get $d kind]] ? "$name/s_axi" : "$name/S_AXI_LITE"}]
    intf [format elas_ctrl_ic/M%02d_AXI $m] $slave
    incr m
  }

  # ---- data: DMA masters -> HP ports, streams -> cores ----------------------
  foreach n $hps {
    set s 0
    foreach d $devs {
      if {[dict get $d hp] != $n} continue
      set name [dict get $d name]
      set masters [expr {[dict get $d kind] eq "dma_grid" ? {M_AXI_MM2S} : {M_AXI_MM2S M_AXI_S2MM}}]
      foreach mst $masters {
        set port [format elas_hp${n}_ic/S%02d $s]
        intf $name/$mst ${port}_AXI
        lappend clk ${port}_ACLK
        lappend rstn ${port}_ARESETN
        incr s
      }
    }
    intf elas_hp${n}_ic/M00_AXI ps7/S_AXI_HP$n
  }
  for {set k 0} {$k < $pairs} {incr k} {
    intf elas_dma_support$k/M_AXIS_MM2S elas_support$k/s_axis_pix
    intf elas_support$k/m_axis_sup elas_dma_support$k/S_AXIS_S2MM
    intf elas_dma_dense$k/M_AXIS_MM2S elas_dense$k/s_axis_pix
    intf elas_dma_grid$k/M_AXIS_MM2S elas_dense$k/s_axis_grid
    intf elas_dense$k/m_axis_disp elas_dma_dense$k/S_AXIS_S2MM
  }
  net {*}$clk
  net {*}$rstn
  net {*}$ic_rstn

  # ---- interrupts: one concat into IRQ_F2P, gaps tied to 0 -------------------
  set n_irq [elas_hw::irq_inputs $pairs]
  set concat [create_bd_cell -type ip -vlnv [ipdef xlconcat] elas_irq]
  set_property CONFIG.NUM_PORTS $n_irq $concat
  set used {}
  foreach q [elas_hw::interrupts $pairs] {
    net [dict get $q cell]/[dict get $q pin] elas_irq/In[dict get $q index]
    lappend used [dict get $q index]
  }
  set zero {}
  for {set i 0} {$i < $n_irq} {incr i} { if {[lsearch -exact $used $i] < 0} { lappend zero elas_irq/In$i } }
  if {[llength $zero]} {
    set c0 [create_bd_cell -type ip -vlnv [ipdef xlconstant] elas_irq_zero]
    set_property -dict [list CONFIG.CONST_VAL 0 CONFIG.CONST_WIDTH 1] $c0
    net elas_irq_zero/dout {*}$zero
  }
  net elas_irq/dout ps7/IRQ_F2P

  # ---- address map: exactly the one of elas_hw ------------------------------
  set gp0 [get_bd_addr_spaces ps7/Data]
  foreach d $devs {
    set name [dict get $d name]
    set seg [expr {[string match *_core [dict get $d kind]] ? "$name/s_axi/reg0" : "$name/S_AXI_LITE/Reg"}]
    assign_bd_address -offset [elas_hw::hex [dict get $d base]] -range [elas_hw::hex [dict get $d size]] \
      -target_address_space $gp0 [get_bd_addr_segs $seg] -force
    if {[dict get $d kind] ne "support_core" && [dict get $d kind] ne "dense_core"} {
      set hp [dict get $d hp]
      set spaces [expr {[dict get $d kind] eq "dma_grid" ? {Data_MM2S} : {Data_MM2S Data_S2MM}}]
      foreach sp $spaces {
        assign_bd_address -offset [elas_hw::hex $elas_hw::ddr_base] -range [elas_hw::hex $elas_hw::ddr_size] \
          -target_address_space [get_bd_addr_spaces $name/$sp] \
          [get_bd_addr_segs ps7/S_AXI_HP$hp/HP${hp}_DDR_LOWOCM] -force
      }
    }
  }
  check_addresses $p
  validate_bd_design
  save_bd_design
}

# Read the assignments back: Vivado must not have moved anything.
proc elas_viv::check_addresses {p} {
  foreach d [elas_hw::devices [dict get $p pairs]] {
    set name [dict get $d name]
    set segname [expr {[string match *_core [dict get $d kind]] ? "reg0" : "Reg"}]
    set seg [get_bd_addr_segs -quiet ps7/Data/SEG_${name}_$segname]
    if {$seg eq ""} {
      log "WARNING: cannot read back ps7/Data/SEG_${name}_$segname; check the address editor"
      continue
    }
    set off [get_property OFFSET $seg]
    set range [get_property RANGE $seg]
    if {$off != [dict get $d base] || $range != [dict get $d size]} {
      error "$name: assigned at $off range $range, the address map says [elas_hw::hex [dict get $d base]] range [elas_hw::hex [dict get $d size]]"
    }
  }
}

proc elas_viv::write_generated {p} {
  foreach f [elas_hw::write_all $p [dict get $p out]] { log "wrote $f" }
}

namespace eval elas_viv { variable state [dict create board_part "" fclk_hz 0] }
