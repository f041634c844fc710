# Structural checks of what scripts/vivado/build.tcl asked the Vivado stub
# to build, against the board contract written out here independently of
# scripts/hw/elas_hw.tcl (names, DMA widths, IRQ order) and against the
# generated address map the flow wrote (OUT/hw/address_map.json).
# Sourced by run-vivado-stub.tcl after the flow ran; check_bd::run returns
# the exit status (0 all hold, 1 a check failed).

source [file join [file dirname [info script]] json.tcl]
namespace eval check_bd { variable failures 0 }

proc check_bd::report {name errs} {
  variable failures
  if {[llength $errs]} {
    incr failures
    puts "check-bd: FAIL $name"
    foreach e [lrange $errs 0 19] { puts "check-bd:   $e" }
    if {[llength $errs] > 20} { puts "check-bd:   ... [expr {[llength $errs] - 20}] more" }
  } else {
    puts "check-bd: ok   $name"
  }
}
proc check_bd::cellprop {cell name} { return [vstub::param $cell $name] }
proc check_bd::net_driver {obj} {
  foreach q [vstub::net_of $obj] { if {[vstub::pin_dir $q] eq "O"} { return $q } }
  return ""
}
proc check_bd::connected {a b} {
  foreach c $vstub::conns {
    if {($a eq [lindex $c 0] && $b eq [lindex $c 1]) || ($b eq [lindex $c 0] && $a eq [lindex $c 1])} { return 1 }
  }
  return 0
}
proc check_bd::under {path dir} {
  set path [file normalize $path]
  return [expr {[string first "$dir/" $path] == 0}]
}

# The contract (docs/hardware.md, board contract of issues 9-11).
proc check_bd::contract_irqs {pairs} {
  set r {}
  for {set k 0} {$k < $pairs} {incr k} {
    set b [expr {8 * $k}]
    lappend r [expr {$b + 0}] elas_support$k/irq_o [expr {$b + 1}] elas_dma_support$k/s2mm_introut \
              [expr {$b + 2}] elas_dense$k/irq_o [expr {$b + 3}] elas_dma_dense$k/s2mm_introut \
              [expr {$b + 4}] elas_dma_grid$k/mm2s_introut [expr {$b + 5}] elas_dma_support$k/mm2s_introut \
              [expr {$b + 6}] elas_dma_dense$k/mm2s_introut
  }
  return $r
}
# name -> {mm2s_stream s2mm_stream} (0 = no S2MM)
proc check_bd::contract_dmas {pairs} {
  set r {}
  for {set k 0} {$k < $pairs} {incr k} {
    lappend r elas_dma_support$k {32 32} elas_dma_dense$k {32 16} elas_dma_grid$k {64 0}
  }
  return $r
}

proc check_bd::run {build_args} {
  variable failures
  set p [elas_hw::parse_options $build_args]
  set pairs [dict get $p pairs]
  set out [dict get $p out]
  set flow [dict get $p flow]
  set cells $vstub::cells
  set bd [expr {$flow ne "ooc"}]
  set impl [expr {$flow eq "impl" || $flow eq "all"}]
  set ooc [expr {$flow eq "ooc" || $flow eq "all"}]

  if {$bd} {
    # ---- every connection names pins of cells that were created -----------
    set created {}
    foreach c [vstub::calls create_bd_cell] { lappend created [lindex $c 1 0] }
    set ports {}
    foreach c [vstub::calls create_bd_intf_port] { lappend ports [lindex $c 1 0] }
    set errs {}
    foreach cmd {connect_bd_intf_net connect_bd_net} {
      foreach c [vstub::calls $cmd] {
        foreach o [vstub::flat [lindex $c 1]] {
          set parts [split [string trimleft $o /] /]
          if {[llength $parts] == 2} {
            if {[lsearch -exact $created [lindex $parts 0]] < 0} { lappend errs "$cmd names $o: no cell [lindex $parts 0] was created" }
          } elseif {[lsearch -exact $ports [lindex $parts 0]] < 0} { lappend errs "$cmd names $o: neither a cell pin nor a created port" }
        }
      }
    }
    if {![llength [vstub::calls connect_bd_net]] || ![llength [vstub::calls connect_bd_intf_net]]} { lappend errs "no connections at all" }
    report "connections name pins of created cells" $errs

    # ---- the cells of the contract ------------------------------------------
    set errs {}
    set want {}
    for {set k 0} {$k < $pairs} {incr k} {
      lappend want elas_support$k elas_dense$k elas_dma_support$k elas_dma_dense$k elas_dma_grid$k
    }
    set have {}
    dict for {n c} $cells { if {[dict get $c ref] in {axi_dma elas_support_wrap elas_dense_wrap}} { lappend have $n } }
    if {[lsort $want] ne [lsort $have]} { lappend errs "cores and DMAs are {[lsort $have]}, the contract says {[lsort $want]}" }
    for {set k 0} {$k < $pairs} {incr k} {
      foreach n [list elas_support$k elas_dense$k] ref {elas_support_wrap elas_dense_wrap} {
        if {[dict exists $cells $n] && [dict get $cells $n ref] ne $ref} { lappend errs "$n is [dict get $cells $n ref], not $ref" }
      }
    }
    report "$pairs pair(s) of cores and DMAs with the contract's names" $errs

    # ---- DMA configuration ----------------------------------------------------
    set errs {}
    foreach {n widths} [contract_dmas $pairs] {
      if {![dict exists $cells $n]} { lappend errs "$n missing"; continue }
      if {[dict get $cells $n ref] ne "axi_dma"} { lappend errs "$n is not an axi_dma"; continue }
      lassign $widths mm2s s2mm
      foreach {k v} [list c_include_sg 0 c_sg_length_width 26 c_include_mm2s 1 c_m_axis_mm2s_tdata_width $mm2s \
                          c_m_axi_mm2s_data_width 64 c_include_s2mm [expr {$s2mm > 0}]] {
        if {[cellprop $n $k] != $v} { lappend errs "$n $k is [cellprop $n $k], expected $v" }
      }
      if {$s2mm} {
        foreach {k v} [list c_s_axis_s2mm_tdata_width $s2mm c_m_axi_s2mm_data_width 64] {
          if {[cellprop $n $k] != $v} { lappend errs "$n $k is [cellprop $n $k], expected $v" }
        }
      }
    }
    report "DMAs: direct mode, length width 26, streams 32/32, 32/16, 64 (MM2S only), MM 64" $errs

    # ---- streams ----------------------------------------------------------------
    set errs {}
    for {set k 0} {$k < $pairs} {incr k} {
      foreach {a b} [list elas_dma_support$k/M_AXIS_MM2S elas_support$k/s_axis_pix elas_support$k/m_axis_sup elas_dma_support$k/S_AXIS_S2MM \
                          elas_dma_dense$k/M_AXIS_MM2S elas_dense$k/s_axis_pix elas_dma_grid$k/M_AXIS_MM2S elas_dense$k/s_axis_grid \
                          elas_dense$k/m_axis_disp elas_dma_dense$k/S_AXIS_S2MM] {
        if {![connected /$a /$b]} { lappend errs "$a is not connected to $b" }
      }
    }
    report "streams: DMA MM2S -> core inputs, core outputs -> DMA S2MM" $errs

    # ---- interrupts ----------------------------------------------------------------
    set errs {}
    set concat [string trimleft [file dirname [net_driver /ps7/IRQ_F2P]] /]
    if {$concat eq "" || ![dict exists $cells $concat] || [dict get $cells $concat ref] ne "xlconcat"} {
      lappend errs "IRQ_F2P is not driven by an xlconcat"
    } else {
      set expected [contract_irqs $pairs]
      set n [expr {[lindex $expected end-1] + 1}]
      if {[cellprop $concat NUM_PORTS] != $n} { lappend errs "$concat has [cellprop $concat NUM_PORTS] inputs, the interrupts need $n" }
      for {set i 0} {$i < [cellprop $concat NUM_PORTS]} {incr i} {
        set drv [net_driver /$concat/In$i]
        set idx [lsearch -exact $expected $i]
        if {$idx >= 0 && $idx % 2 == 0} {
          set src /[lindex $expected [expr {$idx + 1}]]
          if {$drv ne $src} { lappend errs "In$i is driven by '$drv', the contract says $src" }
        } else {
          set c [string trimleft [file dirname $drv] /]
          if {$drv eq "" || [dict get $cells $c ref] ne "xlconstant" || [cellprop $c CONST_VAL] != 0} {
            lappend errs "unused In$i is not tied to a constant 0 (driver '$drv')"
          }
        }
      }
      # no interrupt output is left out
      dict for {cn c} $cells {
        dict for {pin pi} [dict get [vstub::model $cn] pins] {
          if {[lindex $pi 1] eq "intr" && [lindex $pi 0] eq "O"} {
            set on 0
            foreach q [vstub::net_of /$cn/$pin] { if {[string match /$concat/In* $q]} { set on 1 } }
            if {!$on} { lappend errs "interrupt /$cn/$pin does not reach the concat" }
          }
        }
      }
    }
    report "IRQ concat: one input per interrupt in the contract's order, gaps tied to 0" $errs

    # ---- addresses = the generated address map ------------------------------------
    set errs {}
    set mapfile [file join $out hw address_map.json]
    if {![file isfile $mapfile]} {
      lappend errs "$mapfile was not written"
    } else {
      set map [json::read_file $mapfile]
      set gp0 {}
      foreach a $vstub::addr { if {[dict get $a space] eq "/ps7/Data"} { lappend gp0 $a } }
      if {[llength $gp0] != [llength [dict get $map devices]]} {
        lappend errs "[llength $gp0] segments mapped for the PS, the address map has [llength [dict get $map devices]] devices"
      }
      foreach d [dict get $map devices] {
        set n [dict get $d name]
        set seg [expr {[string match *_core [dict get $d kind]] ? "/$n/s_axi/reg0" : "/$n/S_AXI_LITE/Reg"}]
        set hit {}
        foreach a $gp0 { if {[dict get $a seg] eq $seg} { set hit $a } }
        if {$hit eq ""} { lappend errs "$seg is not mapped for the PS"; continue }
        if {[dict get $hit offset] != [dict get $d base] || [dict get $hit range] != [dict get $d size]} {
          lappend errs "$seg at [format 0x%X [dict get $hit offset]]/[format 0x%X [dict get $hit range]], the map says [format 0x%X [dict get $d base]]/[format 0x%X [dict get $d size]]"
        }
        if {[dict get $d hp] >= 0} {
          set hp [dict get $d hp]
          foreach sp [expr {[dict get $d kind] eq "dma_grid" ? {Data_MM2S} : {Data_MM2S Data_S2MM}}] {
            set ok 0
            foreach a $vstub::addr {
              if {[dict get $a space] eq "/$n/$sp" && [dict get $a seg] eq "/ps7/S_AXI_HP$hp/HP${hp}_DDR_LOWOCM" &&
                  [dict get $a offset] == [dict get $map ddr base] && [dict get $a range] == [dict get $map ddr size]} { set ok 1 }
            }
            if {!$ok} { lappend errs "$n/$sp does not map HP$hp DDR at the map's DDR window" }
          }
        }
      }
      # the map itself keeps the contract
      set want {}
      for {set k 0} {$k < $pairs} {incr k} {
        lappend want elas_support$k elas_dense$k elas_dma_support$k elas_dma_dense$k elas_dma_grid$k
      }
      set names {}
      foreach d [dict get $map devices] { lappend names [dict get $d name] }
      if {[lsort $names] ne [lsort $want]} { lappend errs "address map devices {$names}" }
      set windows {}
      foreach d [dict get $map devices] {
        set b [dict get $d base]
        set s [dict get $d size]
        if {$s < 4096} { lappend errs "[dict get $d name] window $s below 4 KiB" }
        if {[string match dma_* [dict get $d kind]] && $s != 0x10000} { lappend errs "[dict get $d name] DMA window $s is not 64 KiB" }
        if {$b < 0x40000000 || $b + $s > 0x80000000} { lappend errs "[dict get $d name] outside the M_AXI_GP0 range" }
        foreach w $windows { if {$b < [lindex $w 1] && [lindex $w 0] < $b + $s} { lappend errs "[dict get $d name] overlaps another window" } }
        lappend windows [list $b [expr {$b + $s}]]
      }
      foreach {i src} [contract_irqs $pairs] {
        set q [lindex [dict get $map interrupts] [lsearch -exact [lmap_index [dict get $map interrupts] index] $i]]
        if {$q eq "" || [dict get $q source] ne $src} { lappend errs "address map IRQ $i is '[expr {$q eq "" ? "" : [dict get $q source]}]', the contract says $src" }
      }
    }
    report "address segments of every core and DMA equal the generated address map" $errs

    # ---- options reach the properties -----------------------------------------------
    set errs {}
    if {[cellprop ps7 PCW_FPGA0_PERIPHERAL_FREQMHZ] != [dict get $p clock_mhz]} {
      lappend errs "PCW_FPGA0_PERIPHERAL_FREQMHZ [cellprop ps7 PCW_FPGA0_PERIPHERAL_FREQMHZ], -clock_mhz [dict get $p clock_mhz]"
    }
    set fclk [vstub::pin_freq /ps7/FCLK_CLK0]
    if {abs($fclk - [dict get $p clock_mhz] * 1e6) > 0.05 * [dict get $p clock_mhz] * 1e6} { lappend errs "FCLK_CLK0 $fclk Hz" }
    for {set k 0} {$k < $pairs} {incr k} {
      foreach n [list elas_support$k elas_dense$k] win [list SupportWindow DenseWindow] opt {support_window dense_window} {
        if {![dict exists $cells $n]} continue
        foreach {prop o} [list NumDisp num_disp MaxWidth max_width MaxHeight max_height $win $opt] {
          if {[cellprop $n $prop] != [dict get $p $o]} { lappend errs "$n CONFIG.$prop [cellprop $n $prop], -$o [dict get $p $o]" }
        }
        if {[vstub::pin_freq /$n/clk_i] != $fclk} { lappend errs "$n/clk_i FREQ_HZ [vstub::pin_freq /$n/clk_i], FCLK_CLK0 $fclk" }
      }
      if {[dict exists $cells elas_dense$k] && [cellprop elas_dense$k MaxGridCols] != [dict get $p max_width] / 4} {
        lappend errs "elas_dense$k MaxGridCols [cellprop elas_dense$k MaxGridCols] is not MaxWidth/4"
      }
      if {[dict exists $cells elas_dense$k] && [cellprop elas_dense$k LutLanes] != [dict get $p dense_lut_lanes]} {
        lappend errs "elas_dense$k CONFIG.LutLanes [cellprop elas_dense$k LutLanes], -dense_lut_lanes [dict get $p dense_lut_lanes]"
      }
    }
    set cp [vstub::calls create_project]
    foreach c $cp {
      if {[dict get [lindex $c 0] -part] ne [dict get $p part]} { lappend errs "create_project -part [dict get [lindex $c 0] -part]" }
    }
    if {[dict exists $vstub::project props board_part]} { set bpset [dict get $vstub::project props board_part] } else { set bpset "" }
    set boards [dict get $vstub::config board_parts]
    if {[dict get $p board] eq "auto" && [llength $boards]} {
      if {$bpset eq ""} { lappend errs "a ZC706 board part is installed but the project has none" }
      if {[vstub::index_of apply_bd_automation] < 0 || [cellprop ps7 preset] ne "board"} { lappend errs "the board preset was not applied" }
    } elseif {[dict get $p board] eq "auto" || [dict get $p board] eq "none"} {
      if {$bpset ne ""} { lappend errs "board part $bpset set although none is wanted/installed" }
      if {[cellprop ps7 preset] ne "ZC706"} { lappend errs "ps7 preset is [cellprop ps7 preset], not the IP's ZC706 preset" }
    } elseif {$bpset ne [dict get $p board]} { lappend errs "board part $bpset, -board [dict get $p board]" }
    report "options reach the properties (clock, D, windows, MaxWidth, MaxHeight, pairs, part, board)" $errs

    # ---- one clock, resets from proc_sys_reset ----------------------------------------
    set errs {}
    dict for {cn c} $cells {
      dict for {pin pi} [dict get [vstub::model $cn] pins] {
        lassign $pi dir type
        if {$dir ne "I"} continue
        set drv [net_driver /$cn/$pin]
        if {$type eq "clk" && $drv ne "/ps7/FCLK_CLK0"} { lappend errs "/$cn/$pin clocked by '$drv'" }
        if {$type eq "rst"} {
          if {$pin eq "ext_reset_in"} {
            if {$drv ne "/ps7/FCLK_RESET0_N"} { lappend errs "/$cn/$pin driven by '$drv'" }
          } elseif {$pin eq "ARESETN" && [dict get $c ref] eq "axi_interconnect"} {
            if {$drv ne "/elas_rst/interconnect_aresetn"} { lappend errs "/$cn/$pin driven by '$drv'" }
          } elseif {$drv ne "/elas_rst/peripheral_aresetn"} { lappend errs "/$cn/$pin driven by '$drv'" }
        }
      }
    }
    set hps {}
    for {set n 0} {$n < 4} {incr n} { if {[cellprop ps7 PCW_USE_S_AXI_HP$n]} { lappend hps $n } }
    if {$hps ne [expr {$pairs == 1 ? {0 1} : {0 1 2 3}}]} { lappend errs "HP ports enabled: {$hps}" }
    foreach n $hps { if {[cellprop ps7 PCW_S_AXI_HP${n}_DATA_WIDTH] != 64} { lappend errs "HP$n is not 64 bits" } }
    report "one clock domain (FCLK_CLK0), resets from proc_sys_reset, HP ports 64-bit" $errs
  }

  # ---- out-of-context synthesis ------------------------------------------------------
  if {$ooc} {
    set errs {}
    set synth [vstub::calls synth_design]
    set tops {}
    foreach s $synth {
      set o [lindex $s 0]
      lappend tops [dict get $o -top]
      if {[dict get $o -mode] ne "out_of_context"} { lappend errs "[dict get $o -top] not out of context" }
      if {[dict get $o -part] ne [dict get $p part]} { lappend errs "[dict get $o -top] part [dict get $o -part]" }
      set g [dict create]
      foreach kv [dict get $o -generic] { lassign [split $kv =] k v; dict set g $k $v }
      set win [expr {[dict get $o -top] eq "elas_support_wrap" ? {SupportWindow support_window} : {DenseWindow dense_window LutLanes dense_lut_lanes}}]
      foreach {k opt} [concat {NumDisp num_disp MaxWidth max_width MaxHeight max_height} $win] {
        if {![dict exists $g $k] || [dict get $g $k] != [dict get $p $opt]} { lappend errs "[dict get $o -top] -generic $k is '[expr {[dict exists $g $k] ? [dict get $g $k] : ""}]', -$opt [dict get $p $opt]" }
      }
    }
    if {[lsort $tops] ne {elas_dense_wrap elas_support_wrap}} { lappend errs "synthesized tops {$tops}" }
    set period [format %.3f [expr {1000.0 / [dict get $p clock_mhz]}]]
    if {![llength $vstub::xdc_clocks]} { lappend errs "no clock constraint read" }
    foreach c $vstub::xdc_clocks {
      if {[format %.3f [lindex $c 1]] ne $period || [lindex $c 2] ne "clk_i"} { lappend errs "clock [lindex $c 2] period [lindex $c 1] in [lindex $c 0], expected $period on clk_i" }
    }
    foreach c [vstub::calls read_xdc] { if {[dict get [lindex $c 0] -mode] ne "out_of_context"} { lappend errs "read_xdc not out of context" } }
    report "out-of-context synthesis of both wrappers with the options and a [set period] ns clock" $errs
  }

  # ---- flow order and outputs ------------------------------------------------------------
  if {$impl} {
    set errs {}
    set order {}
    set i 0
    foreach e $vstub::log {
      lassign $e cmd o pos
      switch -- $cmd {
        validate_bd_design - generate_target - make_wrapper - open_run - get_timing_paths - write_hw_platform { lappend order [list $cmd $i] }
        launch_runs {
          set step [expr {[dict exists $o -to_step] ? "[lindex $pos 0]:[dict get $o -to_step]" : [lindex $pos 0]}]
          lappend order [list "launch_runs $step" $i]
        }
      }
      incr i
    }
    set want {validate_bd_design generate_target make_wrapper {launch_runs synth_1} {launch_runs impl_1} open_run
              get_timing_paths {launch_runs impl_1:write_bitstream} write_hw_platform}
    set last -1
    foreach w $want {
      set at -1
      foreach o $order { if {[lindex $o 0] eq $w && $at < 0 && [lindex $o 1] > $last} { set at [lindex $o 1] } }
      if {$at < 0} { lappend errs "'$w' missing or out of order" } else { set last $at }
    }
    set hw [lindex [vstub::calls write_hw_platform] 0 0]
    if {![dict exists $hw -fixed] || ![dict exists $hw -include_bit]} { lappend errs "write_hw_platform without -fixed -include_bit" }
    report "flow order: validate, generate, wrapper, synth, impl, timing check, bitstream, XSA" $errs
  }
  set errs {}
  foreach f $vstub::outputs { if {![under $f $out]} { lappend errs "$f written outside -out $out" } }
  foreach c [vstub::calls create_project] {
    set pos [lindex $c 1]
    if {[llength $pos] > 1 && ![under [lindex $pos 1] $out]} { lappend errs "project [lindex $pos 1] outside -out" }
  }
  set want {}
  if {$bd} { lappend want hw/address_map.json hw/elas_hw_map.hpp petalinux/system-user.dtsi petalinux/elas-kernel.cfg }
  if {$impl} { lappend want elas_zc706.bit elas_zc706.xsa reports/timing_summary.rpt reports/utilization.rpt summary.txt }
  if {$ooc} { lappend want ooc/elas_support/timing.rpt ooc/elas_dense/utilization.rpt }
  foreach w $want { if {![file isfile [file join $out $w]]} { lappend errs "$w not written into -out" } }
  report "every output inside the -out directory" $errs

  puts "check-bd: [expr {$failures ? "$failures check(s) FAILED" : "all checks hold"}]"
  return [expr {$failures ? 1 : 0}]
}

proc check_bd::lmap_index {list key} {
  set r {}
  foreach d $list { lappend r [dict get $d $key] }
  return $r
}
