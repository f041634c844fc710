# A stub of the Vivado Tcl commands the flow (scripts/vivado) uses, for plain
# tclsh: every command records its arguments (vstub::log), an unknown
# command name is Tcl's "invalid command name" error, an unknown option, a
# missing required option or a wrong number of arguments is an error, and
# the block-design commands keep a small model of the design so that
# mistakes Vivado would reject fail here too:
#   - cells: the Xilinx IPs the flow uses, with their CONFIG parameter names
#     and the pins/interfaces each configuration has (PG021 for axi_dma, the
#     processing_system7, axi_interconnect, proc_sys_reset, xlconcat and
#     xlconstant port names); module references parsed from the Verilog
#     wrapper: its parameters and the interfaces its X_INTERFACE_INFO /
#     X_INTERFACE_PARAMETER attributes declare;
#   - connections name existing pins, one driver per net, an interface net
#     joins one master and one slave of the same bus type, AXI4-Stream TDATA
#     widths match, FREQ_HZ of a clock pin equals its driver's;
#   - assign_bd_address only maps a segment the address space reaches
#     through the interface nets and interconnects, aligned, without overlap;
#   - validate_bd_design: every clock/reset/interface/required input is
#     connected and every reachable segment is mapped;
#   - runs, reports, checkpoints, bitstream and XSA in order, files written
#     as placeholders where the flow asks.
# What the stub cannot know (it is a model, not Vivado): whether the IPs
# accept these values, timing, utilisation, what IP integrator infers beyond
# the attributes. docs/hardware.md lists it.
# Plain Tcl; Tcl 8.6-only commands are removed before the flow runs
# (vstub::tcl85), so the flow stays Tcl 8.5 (Vivado) compatible.

namespace eval vstub {
  variable log {}
  variable cells [dict create]
  variable ports [dict create]
  variable conns {}
  variable nets {}
  variable addr {}
  variable files {}
  variable read_files {}
  variable xdc_clocks {}
  variable project {}
  variable bd ""
  variable bd_state {}
  variable runs [dict create]
  variable design ""
  variable top ""
  variable objprops [dict create]
  variable config [dict create board_parts {} wns 0.250 whs 0.030]
  variable outputs {}
  variable seq 0
}

proc vstub::fail {msg} { error "vivado-stub: $msg" }
proc vstub::warn {msg} { puts stderr "vivado-stub: WARNING: $msg" }

# ---- command definitions -------------------------------------------------------
# spec: -flag | -opt= (value) | -opt*= (repeatable) ; a leading ! marks required.
proc vstub::defcmd {name spec minpos maxpos body} {
  variable specs
  dict set specs $name [list $spec $minpos $maxpos]
  proc ::vstub::cmd_$name {opts pos} $body
  proc ::$name {args} "::vstub::dispatch $name \$args"
}

proc vstub::dispatch {name argv} {
  variable specs
  variable log
  lassign [dict get $specs $name] spec minpos maxpos
  set known [dict create]
  set required {}
  foreach s $spec {
    set req [string match !* $s]
    set s [string trimleft $s !]
    if {[string match {*\*=} $s]} { set kind multi; set s [string range $s 0 end-2]
    } elseif {[string match *= $s]} { set kind value; set s [string range $s 0 end-1]
    } else { set kind flag }
    dict set known $s $kind
    if {$req} { lappend required $s }
  }
  set opts [dict create]
  set pos {}
  for {set i 0} {$i < [llength $argv]} {incr i} {
    set a [lindex $argv $i]
    if {[string match -* $a] && ![string is double -strict $a]} {
      if {![dict exists $known $a]} { fail "$name: unknown option '$a'" }
      switch -- [dict get $known $a] {
        flag  { dict set opts $a 1 }
        value {
          if {$i + 1 >= [llength $argv]} { fail "$name: option $a needs a value" }
          dict set opts $a [lindex $argv [incr i]]
        }
        multi {
          if {$i + 1 >= [llength $argv]} { fail "$name: option $a needs a value" }
          dict lappend opts $a [lindex $argv [incr i]]
        }
      }
    } else {
      lappend pos $a
    }
  }
  foreach r $required { if {![dict exists $opts $r]} { fail "$name: missing required option $r" } }
  if {[llength $pos] < $minpos || ($maxpos >= 0 && [llength $pos] > $maxpos)} {
    fail "$name: expected [expr {$maxpos < 0 ? "at least $minpos" : "$minpos..$maxpos"}] arguments besides options, got [llength $pos] ($pos)"
  }
  lappend log [list $name $opts $pos]
  return [cmd_$name $opts $pos]
}

proc vstub::opt {opts name {default ""}} {
  if {[dict exists $opts $name]} { return [dict get $opts $name] }
  return $default
}
# Flattens positional arguments that are lists of objects.
proc vstub::flat {pos} {
  set r {}
  foreach p $pos { foreach x $p { lappend r $x } }
  return $r
}

# ---- IP models ------------------------------------------------------------------
# Parameter defaults of each IP (CONFIG.<name>); names compare case-blind.
proc vstub::ip_params {ip} {
  switch -- $ip {
    processing_system7 {
      set p [dict create preset None PCW_FPGA0_PERIPHERAL_FREQMHZ 50 PCW_EN_CLK0_PORT 1 PCW_EN_RST0_PORT 1 \
        PCW_USE_M_AXI_GP0 1 PCW_USE_M_AXI_GP1 0 PCW_USE_FABRIC_INTERRUPT 0 PCW_IRQ_F2P_INTR 0 PCW_IRQ_F2P_MODE DIRECT]
      for {set n 0} {$n < 4} {incr n} { dict set p PCW_USE_S_AXI_HP$n 0; dict set p PCW_S_AXI_HP${n}_DATA_WIDTH 64 }
      return $p
    }
    axi_dma {
      return [dict create c_include_sg 1 c_sg_length_width 14 c_sg_include_stscntrl_strm 1 c_micro_dma 0 \
        c_addr_width 32 c_include_mm2s 1 c_include_s2mm 1 c_m_axi_mm2s_data_width 32 c_m_axi_s2mm_data_width 32 \
        c_m_axis_mm2s_tdata_width 32 c_s_axis_s2mm_tdata_width 32 c_mm2s_burst_size 16 c_s2mm_burst_size 16 \
        c_include_mm2s_dre 0 c_include_s2mm_dre 0 c_prmry_is_aclk_async 0]
    }
    axi_interconnect { return [dict create NUM_SI 1 NUM_MI 2 STRATEGY 0] }
    proc_sys_reset   { return [dict create C_EXT_RST_WIDTH 4 C_AUX_RST_WIDTH 4 C_EXT_RESET_HIGH 0] }
    xlconcat         { return [dict create NUM_PORTS 2 IN0_WIDTH 1 IN1_WIDTH 1] }
    xlconstant       { return [dict create CONST_VAL 1 CONST_WIDTH 1] }
  }
  fail "IP '$ip' is not modelled"
}
variable vstub::ipdefs {
  xilinx.com:ip:processing_system7:5.5 xilinx.com:ip:axi_dma:7.1 xilinx.com:ip:axi_interconnect:2.1
  xilinx.com:ip:proc_sys_reset:5.0 xilinx.com:ip:xlconcat:2.1 xilinx.com:ip:xlconstant:1.1
}

proc vstub::param {cell name} {
  variable cells
  set props [dict get $cells $cell props]
  foreach k [dict keys $props] { if {[string equal -nocase $k $name]} { return [dict get $props $k] } }
  fail "$cell has no parameter $name"
}
proc vstub::fclk_hz {mhz} {
  # IO PLL 1000 MHz divided by two 6-bit divisors (UG585): the nearest.
  set n [expr {max(1, round(1000.0 / $mhz))}]
  return [expr {round(1e9 / $n)}]
}

# The pins of a cell as its configuration is now:
#   dict intf {name {mode bus width}} pins {name {dir type width required}}
#        spaces {space intf} segs {intf {seg range}}
proc vstub::model {cell} {
  variable cells
  set c [dict get $cells $cell]
  if {[dict get $c type] eq "module"} { return [dict get $c model] }
  set intf [dict create]
  set pins [dict create]
  set spaces [dict create]
  set segs [dict create]
  switch -- [dict get $c ip] {
    processing_system7 {
      dict set intf DDR {Master ddr 0}
      dict set intf FIXED_IO {Master fixedio 0}
      if {[param $cell PCW_EN_CLK0_PORT]} { dict set pins FCLK_CLK0 [list O clk 1 0] }
      if {[param $cell PCW_EN_RST0_PORT]} { dict set pins FCLK_RESET0_N [list O rst 1 0] }
      if {[param $cell PCW_USE_M_AXI_GP0]} {
        dict set intf M_AXI_GP0 {Master aximm 32}
        dict set pins M_AXI_GP0_ACLK [list I clk 1 1]
        dict set spaces Data M_AXI_GP0
      }
      for {set n 0} {$n < 4} {incr n} {
        if {[param $cell PCW_USE_S_AXI_HP$n]} {
          dict set intf S_AXI_HP$n [list Slave aximm [param $cell PCW_S_AXI_HP${n}_DATA_WIDTH]]
          dict set pins S_AXI_HP${n}_ACLK [list I clk 1 1]
          dict set segs S_AXI_HP$n [list HP${n}_DDR_LOWOCM 0x40000000]
        }
      }
      if {[param $cell PCW_USE_FABRIC_INTERRUPT] && [param $cell PCW_IRQ_F2P_INTR]} {
        dict set pins IRQ_F2P [list I intr 16 1]
      }
    }
    axi_dma {
      dict set intf S_AXI_LITE {Slave aximm 32}
      dict set segs S_AXI_LITE {Reg 0x10000}
      dict set pins s_axi_lite_aclk [list I clk 1 1]
      dict set pins axi_resetn [list I rst 1 1]
      if {[param $cell c_include_sg]} {
        dict set intf M_AXI_SG {Master aximm 32}
        dict set pins m_axi_sg_aclk [list I clk 1 1]
        dict set spaces Data_SG M_AXI_SG
      }
      if {[param $cell c_include_mm2s]} {
        dict set intf M_AXI_MM2S [list Master aximm [param $cell c_m_axi_mm2s_data_width]]
        dict set intf M_AXIS_MM2S [list Master axis [param $cell c_m_axis_mm2s_tdata_width]]
        dict set pins m_axi_mm2s_aclk [list I clk 1 1]
        dict set pins mm2s_introut [list O intr 1 0]
        dict set pins mm2s_prmry_reset_out_n [list O rst 1 0]
        dict set spaces Data_MM2S M_AXI_MM2S
      }
      if {[param $cell c_include_s2mm]} {
        dict set intf M_AXI_S2MM [list Master aximm [param $cell c_m_axi_s2mm_data_width]]
        dict set intf S_AXIS_S2MM [list Slave axis [param $cell c_s_axis_s2mm_tdata_width]]
        dict set pins m_axi_s2mm_aclk [list I clk 1 1]
        dict set pins s2mm_introut [list O intr 1 0]
        dict set pins s2mm_prmry_reset_out_n [list O rst 1 0]
        dict set spaces Data_S2MM M_AXI_S2MM
      }
    }
    axi_interconnect {
      dict set pins ACLK [list I clk 1 1]
      dict set pins ARESETN [list I rst 1 1]
      foreach {side n mode} [list S [param $cell NUM_SI] Slave M [param $cell NUM_MI] Master] {
        for {set i 0} {$i < $n} {incr i} {
          set port [format %s%02d $side $i]
          dict set intf ${port}_AXI [list $mode aximm 0]
          dict set pins ${port}_ACLK [list I clk 1 1]
          dict set pins ${port}_ARESETN [list I rst 1 1]
        }
      }
    }
    proc_sys_reset {
      dict set pins slowest_sync_clk [list I clk 1 1]
      dict set pins ext_reset_in [list I rst 1 1]
      foreach p {aux_reset_in mb_debug_sys_rst dcm_locked} { dict set pins $p [list I data 1 0] }
      foreach p {mb_reset bus_struct_reset peripheral_reset interconnect_aresetn peripheral_aresetn} {
        dict set pins $p [list O rst 1 0]
      }
    }
    xlconcat {
      set w 0
      for {set i 0} {$i < [param $cell NUM_PORTS]} {incr i} {
        dict set pins In$i [list I data 1 1]
        incr w
      }
      dict set pins dout [list O data $w 1]
    }
    xlconstant {
      dict set pins dout [list O data [param $cell CONST_WIDTH] 0]
    }
  }
  return [dict create intf $intf pins $pins spaces $spaces segs $segs]
}

# ---- module references: the Verilog wrapper ------------------------------------
proc vstub::read_text {path} {
  set f [open $path r]
  set t [read $f]
  close $f
  return $t
}
# Every `include of the files resolves in one of dirs (Vivado searches the
# include directories given, not the including file's directory).
proc vstub::check_includes {cmd files dirs} {
  foreach f $files {
    if {![file isfile $f]} continue
    foreach {- inc} [regexp -all -inline {`include\s+"([^"]+)"} [read_text $f]] {
      set found 0
      foreach d $dirs { if {[file isfile [file join $d $inc]]} { set found 1 } }
      if {!$found} { fail "$cmd: [file tail $f] includes $inc, found in no include directory ([join $dirs {, }])" }
    }
  }
}
proc vstub::module_files {name} {
  variable files
  set r {}
  foreach f $files {
    if {![file isfile $f]} continue
    if {[regexp "(^|\\n)\\s*module\\s+$name\\M" [read_text $f]]} { lappend r $f }
  }
  return $r
}
# -> dict params {name default} model {...} (the model of vstub::model)
proc vstub::parse_module {name} {
  set where [module_files $name]
  if {![llength $where]} { fail "create_bd_cell: module '$name' is not defined in the project's files" }
  set vfiles {}
  foreach f $where { if {[file extension $f] eq ".v"} { lappend vfiles $f } }
  if {![llength $vfiles]} {
    fail "create_bd_cell: module '$name' is only in SystemVerilog ($where): a module reference needs a Verilog top"
  }
  set text [read_text [lindex $vfiles 0]]
  set params [dict create]
  foreach {all pname pdef} [regexp -all -inline {parameter\s+(?:integer\s+)?(\w+)\s*=\s*([^,\n]+?)\s*(?:,|\n|\))} $text] {
    dict set params $pname $pdef
  }
  set ports [dict create]
  set ifs [dict create]
  set ifparams [dict create]
  set re {((?:\(\*[^*]*\*\)\s*)*)(input|output)\s+wire\s*(?:\[(\d+):(\d+)\]\s*)?(\w+)}
  foreach {all attrs dir hi lo pname} [regexp -all -inline $re $text] {
    set width [expr {$hi eq "" ? 1 : $hi - $lo + 1}]
    set info ""
    set ipar ""
    regexp {X_INTERFACE_INFO\s*=\s*"([^"]*)"} $attrs -> info
    regexp {X_INTERFACE_PARAMETER\s*=\s*"([^"]*)"} $attrs -> ipar
    dict set ports $pname [list [expr {$dir eq "input" ? "I" : "O"}] $width $info]
    if {$info ne ""} {
      lassign $info vlnv ifname logical
      dict lappend ifs $ifname [list $vlnv $logical $pname $dir $width]
    }
    if {$ipar ne ""} {
      set d [dict create]
      foreach item [split $ipar ,] {
        set item [string trim $item]
        dict set d [lindex $item 0] [lrange $item 1 end]
      }
      if {![dict exists $d XIL_INTERFACENAME]} { fail "$name: X_INTERFACE_PARAMETER of $pname has no XIL_INTERFACENAME" }
      dict set ifparams [dict get $d XIL_INTERFACENAME] $d
    }
  }
  if {![dict size $ports]} { fail "$name: no ports parsed" }
  set intf [dict create]
  set pins [dict create]
  set segs [dict create]
  set clocks [dict create]
  set covered {}
  dict for {ifname members} $ifs {
    set vlnv [lindex $members 0 0]
    foreach m $members {
      if {[lindex $m 0] ne $vlnv} { fail "$name: interface $ifname mixes $vlnv and [lindex $m 0]" }
      lappend covered [lindex $m 2]
    }
    set sig [dict create]
    foreach m $members { dict set sig [lindex $m 1] [list [lindex $m 3] [lindex $m 4]] }
    switch -- $vlnv {
      xilinx.com:interface:axis:1.0 {
        foreach l {TDATA TVALID TREADY} { if {![dict exists $sig $l]} { fail "$name: AXI4-Stream $ifname has no $l" } }
        set mode [expr {[lindex [dict get $sig TVALID] 0] eq "output" ? "Master" : "Slave"}]
        foreach l [dict keys $sig] {
          set out [expr {[lindex [dict get $sig $l] 0] eq "output"}]
          set want [expr {$l eq "TREADY" ? $mode eq "Slave" : $mode eq "Master"}]
          if {$out != $want} { fail "$name: $ifname $l has the wrong direction for a $mode" }
        }
        dict set intf $ifname [list $mode axis [lindex [dict get $sig TDATA] 1]]
      }
      xilinx.com:interface:aximm:1.0 {
        foreach l {AWADDR AWVALID AWREADY WDATA WSTRB WVALID WREADY BRESP BVALID BREADY ARADDR ARVALID ARREADY RDATA RRESP RVALID RREADY} {
          if {![dict exists $sig $l]} { fail "$name: AXI4-Lite $ifname has no $l" }
        }
        if {[lindex [dict get $sig AWADDR] 0] ne "input"} { fail "$name: $ifname is not a slave" }
        if {![dict exists $ifparams $ifname] || [dict get $ifparams $ifname PROTOCOL] ne "AXI4LITE"} {
          fail "$name: $ifname has no X_INTERFACE_PARAMETER PROTOCOL AXI4LITE"
        }
        set aw [lindex [dict get $sig AWADDR] 1]
        dict set intf $ifname [list Slave aximm [lindex [dict get $sig WDATA] 1]]
        dict set segs $ifname [list reg0 [format 0x%X [expr {max(4096, 1 << $aw)}]]]
      }
      xilinx.com:signal:clock:1.0 - xilinx.com:signal:reset:1.0 - xilinx.com:signal:interrupt:1.0 {
        if {[llength $members] != 1} { fail "$name: signal interface $ifname has [llength $members] ports" }
        set m [lindex $members 0]
        set type [dict get {xilinx.com:signal:clock:1.0 clk xilinx.com:signal:reset:1.0 rst xilinx.com:signal:interrupt:1.0 intr} $vlnv]
        set dir [expr {[lindex $m 3] eq "input" ? "I" : "O"}]
        dict set pins [lindex $m 2] [list $dir $type [lindex $m 4] 1]
        if {![dict exists $ifparams $ifname]} { fail "$name: $type $ifname has no X_INTERFACE_PARAMETER" }
        set ip [dict get $ifparams $ifname]
        switch -- $type {
          clk {
            foreach k {ASSOCIATED_BUSIF ASSOCIATED_RESET FREQ_HZ} {
              if {![dict exists $ip $k]} { fail "$name: clock $ifname has no $k" }
            }
            dict set clocks [lindex $m 2] $ip
          }
          rst  { if {![dict exists $ip POLARITY]} { fail "$name: reset $ifname has no POLARITY" } }
          intr { if {![dict exists $ip SENSITIVITY]} { fail "$name: interrupt $ifname has no SENSITIVITY" } }
        }
      }
      default { fail "$name: interface type $vlnv is not modelled" }
    }
  }
  # every bus interface belongs to a clock; associations name real things
  set assoc {}
  dict for {clk ip} $clocks {
    foreach b [split [dict get $ip ASSOCIATED_BUSIF] :] {
      if {![dict exists $intf $b]} { fail "$name: clock $clk ASSOCIATED_BUSIF names '$b', not a bus interface" }
      lappend assoc $b
    }
    set r [dict get $ip ASSOCIATED_RESET]
    if {![dict exists $pins $r] || [lindex [dict get $pins $r] 1] ne "rst"} {
      fail "$name: clock $clk ASSOCIATED_RESET names '$r', not a reset"
    }
  }
  foreach b [dict keys $intf] { if {[lsearch -exact $assoc $b] < 0} { fail "$name: bus interface $b has no clock (ASSOCIATED_BUSIF)" } }
  dict for {pname pd} $ports {
    if {[lsearch -exact $covered $pname] < 0} {
      dict set pins $pname [list [lindex $pd 0] data [lindex $pd 1] [expr {[lindex $pd 0] eq "I"}]]
    }
  }
  return [dict create params $params clocks $clocks \
    model [dict create intf $intf pins $pins spaces [dict create] segs $segs]]
}

# ---- object lookup ----------------------------------------------------------------
proc vstub::norm {path} { return /[string trimleft $path /] }
proc vstub::split_pin {obj} {
  set parts [split [string trimleft $obj /] /]
  if {[llength $parts] != 2} { return {} }
  return $parts
}
proc vstub::pin_info {obj} {
  variable cells
  variable ports
  set pp [split_pin $obj]
  if {[llength $pp] == 0} {
    set n [string trimleft $obj /]
    if {[dict exists $ports $n] && [dict get $ports $n kind] eq "pin"} { return [list port [dict get $ports $n]] }
    return {}
  }
  lassign $pp cell pin
  if {![dict exists $cells $cell]} { return {} }
  set m [model $cell]
  if {[dict exists $m pins $pin]} { return [list pin [dict get $m pins $pin]] }
  return {}
}
proc vstub::intf_info {obj} {
  variable cells
  variable ports
  set pp [split_pin $obj]
  if {[llength $pp] == 0} {
    set n [string trimleft $obj /]
    if {[dict exists $ports $n] && [dict get $ports $n kind] eq "intf"} { return [dict get $ports $n info] }
    return {}
  }
  lassign $pp cell pin
  if {![dict exists $cells $cell]} { return {} }
  set m [model $cell]
  if {[dict exists $m intf $pin]} { return [dict get $m intf $pin] }
  return {}
}
proc vstub::getter {what objs exists} {
  set r {}
  foreach o [flat $objs] {
    set n [norm $o]
    if {[{*}$exists $n]} { lappend r $n } else { warn "$what: no object matches '$o'" }
  }
  return $r
}

# ---- project, files, synthesis ---------------------------------------------------
vstub::defcmd version {-short} 0 0 { return "stub" }
vstub::defcmd create_project {-part= -force -in_memory} 0 2 {
  variable project
  variable runs
  variable files
  if {[dict size $project]} { fail "create_project: a project is already open" }
  set name [expr {[llength $pos] ? [lindex $pos 0] : "project_1"}]
  set dir [expr {[llength $pos] > 1 ? [file normalize [lindex $pos 1]] : ""}]
  if {![dict exists $opts -in_memory] && $dir eq ""} { fail "create_project: no directory" }
  if {$dir ne ""} { file mkdir $dir }
  set project [dict create name $name dir $dir part [opt $opts -part] in_memory [dict exists $opts -in_memory] \
    props [dict create]]
  set files {}
  if {$dir ne ""} {
    foreach r {synth_1 impl_1} {
      dict set runs $r [dict create state new status "Not started" progress 0% dir [file join $dir $name.runs $r]]
    }
  }
  return $name
}
vstub::defcmd current_project {} 0 0 {
  variable project
  if {![dict size $project]} { fail "current_project: no project" }
  return [dict get $project name]
}
vstub::defcmd close_project {} 0 0 {
  variable project
  variable design
  variable read_files
  set project {}
  set design ""
  set read_files {}
  return ""
}
vstub::defcmd current_fileset {-constrset -simset} 0 0 {
  if {[dict exists $opts -constrset]} { return constrs_1 }
  if {[dict exists $opts -simset]} { return sim_1 }
  return sources_1
}
vstub::defcmd add_files {-norecurse -fileset= -quiet} 1 -1 {
  variable files
  variable project
  if {![dict size $project] || [dict get $project in_memory]} { fail "add_files: no project open" }
  foreach f [flat $pos] {
    set f [file normalize $f]
    if {![file exists $f]} { fail "add_files: $f does not exist" }
    if {[lsearch -exact $files $f] < 0} { lappend files $f }
  }
  return ""
}
vstub::defcmd update_compile_order {-fileset= -quiet} 0 0 { return "" }
vstub::defcmd get_files {-quiet -of_objects= -all} 0 -1 {
  variable files
  set r {}
  foreach pat [flat $pos] {
    foreach f $files {
      if {[string match $pat $f] || [string match $pat [file tail $f]]} { lappend r $f }
    }
  }
  if {![llength $r] && ![dict exists $opts -quiet]} { warn "get_files: nothing matches $pos" }
  return $r
}
vstub::defcmd read_verilog {-sv -library=} 1 -1 {
  variable read_files
  variable files
  foreach f [flat $pos] {
    if {![file isfile $f]} { fail "read_verilog: $f does not exist" }
    if {[dict exists $opts -sv] != ([file extension $f] eq ".sv")} {
      fail "read_verilog: [file tail $f] read [expr {[dict exists $opts -sv] ? "with" : "without"}] -sv"
    }
    lappend read_files [file normalize $f]
  }
  return ""
}
vstub::defcmd read_xdc {-mode= -unmanaged -ref=} 1 1 {
  variable xdc_clocks
  set f [lindex $pos 0]
  if {![file isfile $f]} { fail "read_xdc: $f does not exist" }
  set mode [opt $opts -mode default]
  if {$mode ne "default" && $mode ne "out_of_context"} { fail "read_xdc: -mode $mode" }
  foreach {all period port} [regexp -all -inline {create_clock\s+-period\s+([0-9.]+)\s.*?\[get_ports\s+(\w+)\]} [read_text $f]] {
    lappend xdc_clocks [list $f $period $port]
  }
  return ""
}
vstub::defcmd synth_design {!-top= -part= -mode= -generic*= -flatten_hierarchy= -directive= -include_dirs=} 0 0 {
  variable read_files
  variable design
  variable files
  set saved $files
  set files $read_files
  set top [dict get $opts -top]
  set where [module_files $top]
  set files $saved
  if {![llength $where]} { fail "synth_design: top module $top not found in the files read" }
  set mode [opt $opts -mode default]
  if {$mode ne "default" && $mode ne "out_of_context"} { fail "synth_design: -mode $mode" }
  check_includes synth_design $read_files [opt $opts -include_dirs {}]
  set text [read_text [lindex $where 0]]
  foreach g [opt $opts -generic] {
    if {![regexp {^(\w+)=(.+)$} $g -> name value]} { fail "synth_design: -generic '$g' is not NAME=VALUE" }
    if {![regexp "parameter\\s+(integer\\s+|int\\s+unsigned\\s+)?$name\\M" $text]} {
      fail "synth_design: $top has no parameter $name"
    }
  }
  set design synth
  return ""
}
proc vstub::need_design {cmd} {
  variable design
  if {$design eq ""} { fail "$cmd: no design open" }
}
proc vstub::placeholder {path what} {
  variable outputs
  file mkdir [file dirname $path]
  set f [open $path w]
  puts $f "vivado-stub placeholder: $what"
  close $f
  lappend outputs [file normalize $path]
}
vstub::defcmd report_utilization {-file= -hierarchical -hierarchical_depth=} 0 0 {
  need_design report_utilization
  if {[dict exists $opts -file]} { placeholder [dict get $opts -file] report_utilization }
  return ""
}
vstub::defcmd report_timing_summary {-file= -max_paths= -report_unconstrained -warn_on_violation -delay_type=} 0 0 {
  need_design report_timing_summary
  if {[dict exists $opts -file]} { placeholder [dict get $opts -file] report_timing_summary }
  return ""
}
vstub::defcmd get_timing_paths {-max_paths= -nworst= -setup -hold -delay_type=} 0 0 {
  variable config
  need_design get_timing_paths
  if {[dict exists $opts -hold]} { return path_hold }
  return path_setup
}
vstub::defcmd write_checkpoint {-force} 1 1 {
  need_design write_checkpoint
  placeholder [lindex $pos 0] write_checkpoint
  return ""
}
vstub::defcmd close_design {} 0 0 {
  variable design
  need_design close_design
  set design ""
  return ""
}

# ---- properties -------------------------------------------------------------------
proc vstub::object_kind {obj} {
  variable cells
  variable runs
  variable project
  variable files
  if {$obj in {path_setup path_hold}} { return timing_path }
  if {[dict size $runs] && [dict exists $runs $obj]} { return run }
  if {[dict size $project] && $obj eq [dict get $project name]} { return project }
  if {$obj in {sources_1 constrs_1 sim_1}} { return fileset }
  if {[lsearch -exact $files $obj] >= 0} { return file }
  set c [string trimleft $obj /]
  if {[string first / $c] < 0 && [dict exists $cells $c]} { return cell }
  if {[llength [pin_info $obj]]} { return pin }
  if {[llength [intf_info $obj]]} { return intf_pin }
  if {[seg_exists $obj]} { return addr_seg }
  return ""
}
vstub::defcmd set_property {-dict= -quiet} 1 -1 {
  if {[dict exists $opts -dict]} {
    set kv [dict get $opts -dict]
    set objs [flat $pos]
  } else {
    if {[llength $pos] < 3} { fail "set_property: expected name value objects" }
    set kv [lrange $pos 0 1]
    set objs [flat [lrange $pos 2 end]]
  }
  if {[llength $kv] % 2} { fail "set_property: odd -dict list" }
  if {![llength $objs]} { fail "set_property: no objects" }
  foreach obj $objs {
    set kind [object_kind $obj]
    if {$kind eq ""} { fail "set_property: '$obj' is not an object" }
    foreach {k v} $kv { set_one $kind $obj $k $v }
  }
  return ""
}
proc vstub::set_one {kind obj k v} {
  variable cells
  variable project
  variable objprops
  variable config
  variable top
  switch -- $kind {
    cell {
      set cell [string trimleft $obj /]
      if {![string match -nocase CONFIG.* $k]} { fail "set_property: $k on cell $cell" }
      set name [string range $k 7 end]
      set props [dict get $cells $cell props]
      set key ""
      foreach p [dict keys $props] { if {[string equal -nocase $p $name]} { set key $p } }
      if {$key eq ""} { fail "set_property: cell $cell ([dict get $cells $cell ref]) has no parameter $name" }
      dict set cells $cell props $key $v
    }
    pin {
      if {![string equal -nocase $k CONFIG.FREQ_HZ]} { fail "set_property: $k on pin $obj is not modelled" }
      dict set objprops $obj FREQ_HZ $v
    }
    project {
      if {[string equal -nocase $k board_part]} {
        if {[lsearch -exact [dict get $config board_parts] $v] < 0} { fail "set_property: board part $v is not installed" }
      } elseif {![string equal -nocase $k target_language]} { fail "set_property: project property $k is not modelled" }
      dict set project props [string tolower $k] $v
    }
    fileset {
      if {[string equal -nocase $k include_dirs]} {
        foreach d $v { if {![file isdirectory $d]} { fail "set_property: include_dirs: $d is not a directory" } }
        variable include_dirs $v
      } elseif {[string equal -nocase $k top]} {
        set top $v
      } else {
        fail "set_property: fileset property $k is not modelled"
      }
    }
    default { dict set objprops $obj $k $v }
  }
}
vstub::defcmd get_property {-quiet} 2 2 {
  variable cells
  variable objprops
  variable runs
  variable config
  variable project
  variable addr
  lassign $pos k obj
  set kind [object_kind $obj]
  switch -- $kind {
    cell {
      if {[string match -nocase CONFIG.* $k]} { return [param [string trimleft $obj /] [string range $k 7 end]] }
    }
    pin {
      if {[string equal -nocase $k CONFIG.FREQ_HZ]} { return [pin_freq $obj] }
    }
    run {
      switch -nocase -- $k {
        PROGRESS { return [dict get $runs $obj progress] }
        STATUS { return [dict get $runs $obj status] }
        DIRECTORY { return [dict get $runs $obj dir] }
      }
    }
    timing_path {
      if {[string equal -nocase $k SLACK]} { return [dict get $config [expr {$obj eq "path_hold" ? "whs" : "wns"}]] }
    }
    addr_seg {
      foreach a $addr {
        if {[dict get $a name] eq $obj} {
          switch -nocase -- $k {
            OFFSET { return [dict get $a offset] }
            RANGE { return [dict get $a range] }
          }
        }
      }
    }
  }
  fail "get_property: $k of '$obj' ($kind) is not modelled"
}
proc vstub::pin_freq {obj} {
  variable objprops
  if {[dict exists $objprops $obj FREQ_HZ]} { return [dict get $objprops $obj FREQ_HZ] }
  lassign [split_pin $obj] cell pin
  variable cells
  if {[dict get $cells $cell type] eq "ip" && [dict get $cells $cell ip] eq "processing_system7" && $pin eq "FCLK_CLK0"} {
    return [fclk_hz [param $cell PCW_FPGA0_PERIPHERAL_FREQMHZ]]
  }
  if {[dict get $cells $cell type] eq "module"} {
    set clocks [dict get $cells $cell clocks]
    if {[dict exists $clocks $pin]} { return [dict get $clocks $pin FREQ_HZ] }
  }
  fail "get_property: FREQ_HZ of $obj is not modelled"
}

# ---- IP catalog and board parts ------------------------------------------------
vstub::defcmd get_ipdefs {-all -quiet -filter=} 0 1 {
  variable ipdefs
  if {[dict exists $opts -filter]} { fail "get_ipdefs: -filter is not modelled" }
  set r {}
  foreach d $ipdefs { if {![llength $pos] || [string match [lindex $pos 0] $d]} { lappend r $d } }
  return $r
}
vstub::defcmd get_board_parts {-quiet -latest_file_version} 0 1 {
  variable config
  set r {}
  foreach b [dict get $config board_parts] { if {![llength $pos] || [string match [lindex $pos 0] $b]} { lappend r $b } }
  return $r
}

# ---- block design -----------------------------------------------------------------
vstub::defcmd create_bd_design {-dir=} 1 1 {
  variable bd
  variable project
  variable files
  if {![dict size $project] || [dict get $project in_memory]} { fail "create_bd_design: no project" }
  if {$bd ne ""} { fail "create_bd_design: $bd exists" }
  set bd [lindex $pos 0]
  set dir [file join [dict get $project dir] [dict get $project name].srcs sources_1 bd $bd]
  lappend files [file join $dir $bd.bd]
  return $bd
}
vstub::defcmd current_bd_design {-quiet} 0 1 { variable bd; return $bd }
vstub::defcmd create_bd_cell {!-type= -vlnv= -reference=} 1 1 {
  variable cells
  variable ipdefs
  variable bd
  if {$bd eq ""} { fail "create_bd_cell: no block design" }
  set name [lindex $pos 0]
  if {![regexp {^[A-Za-z_][A-Za-z0-9_]*$} $name]} { fail "create_bd_cell: bad cell name '$name'" }
  if {[dict exists $cells $name]} { fail "create_bd_cell: cell $name exists" }
  switch -- [dict get $opts -type] {
    ip {
      set vlnv [opt $opts -vlnv]
      if {$vlnv eq ""} { fail "create_bd_cell -type ip: missing -vlnv" }
      if {[lsearch -exact $ipdefs $vlnv] < 0} { fail "create_bd_cell: IP $vlnv is not in the catalog" }
      set ip [lindex [split $vlnv :] 2]
      dict set cells $name [dict create type ip vlnv $vlnv ip $ip ref $ip props [ip_params $ip]]
    }
    module {
      set ref [opt $opts -reference]
      if {$ref eq ""} { fail "create_bd_cell -type module: missing -reference" }
      set m [parse_module $ref]
      dict set cells $name [dict create type module ref $ref props [dict get $m params] \
        model [dict get $m model] clocks [dict get $m clocks]]
    }
    default { fail "create_bd_cell: -type [dict get $opts -type] is not modelled" }
  }
  return /$name
}
vstub::defcmd create_bd_intf_port {!-mode= !-vlnv=} 1 1 {
  variable ports
  set n [lindex $pos 0]
  set bus [dict get {xilinx.com:interface:ddrx_rtl:1.0 ddr xilinx.com:display_processing_system7:fixedio_rtl:1.0 fixedio} \
    [dict get $opts -vlnv]]
  # an external port faces the inside with the opposite mode
  set inner [expr {[dict get $opts -mode] eq "Master" ? "Slave" : "Master"}]
  dict set ports $n [dict create kind intf info [list $inner $bus 0] mode [dict get $opts -mode]]
  return /$n
}
vstub::defcmd get_bd_cells {-quiet} 0 -1 {
  return [getter get_bd_cells $pos {apply {{n} {dict exists $::vstub::cells [string trimleft $n /]}}}]
}
vstub::defcmd get_bd_pins {-quiet} 1 -1 {
  return [getter get_bd_pins $pos {apply {{n} {expr {[llength [::vstub::pin_info $n]] > 0}}}}]
}
vstub::defcmd get_bd_intf_pins {-quiet} 1 -1 {
  return [getter get_bd_intf_pins $pos {apply {{n} {expr {[llength [::vstub::split_pin $n]] && [llength [::vstub::intf_info $n]]}}}}]
}
vstub::defcmd get_bd_intf_ports {-quiet} 1 -1 {
  return [getter get_bd_intf_ports $pos {apply {{n} {expr {[dict exists $::vstub::ports [string trimleft $n /]]}}}}]
}
vstub::defcmd apply_bd_automation {!-rule= -config=} 1 1 {
  variable project
  variable cells
  set cell [string trimleft [lindex $pos 0] /]
  if {[dict get $opts -rule] ne "xilinx.com:bd_rule:processing_system7"} { fail "apply_bd_automation: rule [dict get $opts -rule] is not modelled" }
  if {![dict exists $cells $cell] || [dict get $cells $cell ref] ne "processing_system7"} { fail "apply_bd_automation: $cell is not a processing_system7" }
  set cfg [opt $opts -config]
  if {[dict exists $cfg apply_board_preset] && [dict get $cfg apply_board_preset]} {
    if {![dict exists $project props board_part]} { fail "apply_bd_automation: apply_board_preset without a board part" }
    dict set cells $cell props preset board
  }
  if {[dict exists $cfg make_external]} {
    foreach e [split [dict get $cfg make_external] ,] {
      set e [string trim $e]
      set vlnv [dict get {DDR xilinx.com:interface:ddrx_rtl:1.0 FIXED_IO xilinx.com:display_processing_system7:fixedio_rtl:1.0} $e]
      ::create_bd_intf_port -mode Master -vlnv $vlnv $e
      ::connect_bd_intf_net [::get_bd_intf_ports $e] [::get_bd_intf_pins $cell/$e]
    }
  }
  return ""
}

vstub::defcmd connect_bd_intf_net {-intf_net= -boundary_type=} 2 2 {
  variable conns
  set ends {}
  foreach o $pos {
    if {$o eq ""} { fail "connect_bd_intf_net: an empty object (a get_bd_* above matched nothing)" }
    set info [intf_info $o]
    if {![llength $info]} { fail "connect_bd_intf_net: '$o' is not an interface pin or port" }
    foreach c $conns { if {[lsearch -exact $c [norm $o]] >= 0} { fail "connect_bd_intf_net: [norm $o] is already connected" } }
    lappend ends [list [norm $o] $info]
  }
  lassign $ends a b
  lassign [lindex $a 1] ma ba wa
  lassign [lindex $b 1] mb bb wb
  if {$ba ne $bb} { fail "connect_bd_intf_net: [lindex $a 0] ($ba) and [lindex $b 0] ($bb) are different bus types" }
  if {$ma eq $mb} { fail "connect_bd_intf_net: [lindex $a 0] and [lindex $b 0] are both ${ma}s" }
  lappend conns [list [lindex $a 0] [lindex $b 0]]
  return ""
}
vstub::defcmd connect_bd_net {-net=} 2 -1 {
  variable nets
  set objs [flat $pos]
  set merged {}
  set keep {}
  if {[llength $objs] < 2} { fail "connect_bd_net: fewer than two pins ({$pos}; a get_bd_pins above matched nothing?)" }
  foreach o $objs {
    if {![llength [pin_info $o]]} { fail "connect_bd_net: '$o' is not a pin" }
  }
  set new {}
  foreach o $objs { lappend new [norm $o] }
  foreach n $nets {
    set hit 0
    foreach o $new { if {[lsearch -exact $n $o] >= 0} { set hit 1 } }
    if {$hit} { set new [lsort -unique [concat $new $n]] } else { lappend keep $n }
  }
  set drivers {}
  foreach o $new { if {[pin_dir $o] eq "O"} { lappend drivers $o } }
  if {[llength $drivers] != 1} { fail "connect_bd_net: net {$new} has [llength $drivers] drivers" }
  set nets [concat $keep [list $new]]
  return ""
}
proc vstub::pin_dir {obj} {
  set pi [pin_info $obj]
  return [lindex $pi 1 0]
}
proc vstub::net_of {obj} {
  variable nets
  foreach n $nets { if {[lsearch -exact $n $obj] >= 0} { return $n } }
  return {}
}

# ---- addresses ----------------------------------------------------------------------
proc vstub::seg_exists {obj} {
  variable cells
  variable addr
  foreach a $addr { if {[dict get $a name] eq $obj} { return 1 } }
  set parts [split [string trimleft $obj /] /]
  if {[llength $parts] != 3} { return 0 }
  lassign $parts cell ifn seg
  if {![dict exists $cells $cell]} { return 0 }
  set m [model $cell]
  return [expr {[dict exists $m segs $ifn] && [lindex [dict get $m segs $ifn] 0] eq $seg}]
}
proc vstub::space_exists {obj} {
  variable cells
  set parts [split [string trimleft $obj /] /]
  if {[llength $parts] != 2} { return 0 }
  lassign $parts cell sp
  if {![dict exists $cells $cell]} { return 0 }
  return [dict exists [model $cell] spaces $sp]
}
vstub::defcmd get_bd_addr_spaces {-quiet} 1 -1 {
  return [getter get_bd_addr_spaces $pos ::vstub::space_exists]
}
vstub::defcmd get_bd_addr_segs {-quiet -of_objects=} 0 -1 {
  set r {}
  foreach o [flat $pos] {
    set n [norm $o]
    if {[seg_exists $n]} { lappend r $n } elseif {![dict exists $opts -quiet]} { warn "get_bd_addr_segs: no segment '$o'" }
  }
  return $r
}
# Slave segments an address space reaches: interface nets, through
# interconnects (every SI to every MI).
proc vstub::reach {space} {
  variable conns
  variable cells
  lassign [split [string trimleft $space /] /] cell sp
  set start /$cell/[dict get [model $cell] spaces $sp]
  set todo [list $start]
  set seen {}
  set found {}
  while {[llength $todo]} {
    set p [lindex $todo 0]
    set todo [lrange $todo 1 end]
    if {[lsearch -exact $seen $p] >= 0} continue
    lappend seen $p
    set peer ""
    foreach c $conns {
      if {[lindex $c 0] eq $p} { set peer [lindex $c 1] }
      if {[lindex $c 1] eq $p} { set peer [lindex $c 0] }
    }
    if {$peer eq "" || [llength [split_pin $peer]] == 0} continue
    lassign [split_pin $peer] pc pi
    set m [model $pc]
    if {[dict get $cells $pc ref] eq "axi_interconnect" && [string match S*_AXI $pi]} {
      foreach i [dict keys [dict get $m intf]] { if {[string match M*_AXI $i]} { lappend todo /$pc/$i } }
    } elseif {[dict exists $m segs $pi]} {
      lappend found /$pc/$pi/[lindex [dict get $m segs $pi] 0]
    }
  }
  return $found
}
vstub::defcmd assign_bd_address {-offset= -range= -target_address_space= -force -quiet} 1 -1 {
  variable addr
  variable cells
  if {![dict exists $opts -offset] || ![dict exists $opts -range]} {
    fail "assign_bd_address without -offset and -range (automatic assignment) is not modelled"
  }
  set off [expr {[dict get $opts -offset]}]
  set range [expr {[dict get $opts -range]}]
  if {$range < 4096 || ($range & ($range - 1))} { fail "assign_bd_address: range [dict get $opts -range] is not a power of two >= 4K" }
  if {$off % $range} { fail "assign_bd_address: offset [dict get $opts -offset] is not aligned to its range" }
  set segs [flat $pos]
  if {![llength $segs]} { fail "assign_bd_address: no segment" }
  foreach seg $segs {
    if {![seg_exists $seg]} { fail "assign_bd_address: '$seg' is not an address segment" }
    set spaces {}
    if {[dict exists $opts -target_address_space]} {
      set sp [dict get $opts -target_address_space]
      if {![space_exists $sp]} { fail "assign_bd_address: '$sp' is not an address space" }
      set spaces [list [norm $sp]]
    } else {
      foreach c [dict keys $cells] { foreach s [dict keys [dict get [model $c] spaces]] { lappend spaces /$c/$s } }
    }
    set mapped 0
    foreach sp $spaces {
      if {[lsearch -exact [reach $sp] $seg] < 0} {
        if {[dict exists $opts -target_address_space]} { fail "assign_bd_address: $sp does not reach $seg" }
        continue
      }
      foreach a $addr {
        if {[dict get $a space] ne $sp} continue
        if {[dict get $a seg] eq $seg} { fail "assign_bd_address: $seg is already mapped in $sp" }
        if {$off < [dict get $a offset] + [dict get $a range] && [dict get $a offset] < $off + $range} {
          fail "assign_bd_address: $seg at [dict get $opts -offset] overlaps [dict get $a seg] in $sp"
        }
      }
      lassign [split [string trimleft $seg /] /] sc si sn
      lappend addr [dict create space $sp seg $seg offset $off range $range name $sp/SEG_${sc}_$sn]
      incr mapped
    }
    if {!$mapped} { fail "assign_bd_address: no address space reaches $seg" }
  }
  return ""
}

# ---- validation ----------------------------------------------------------------------
vstub::defcmd validate_bd_design {-force} 0 0 {
  variable cells
  variable conns
  variable nets
  variable addr
  variable bd_state
  set errs {}
  dict for {cell c} $cells {
    set m [model $cell]
    dict for {pin pi} [dict get $m pins] {
      lassign $pi dir type width required
      set o /$cell/$pin
      if {$dir eq "I" && ($required || $type in {clk rst})} {
        if {![llength [net_of $o]]} { lappend errs "$o ($type input) is not connected" }
      }
      if {$type eq "clk" && $dir eq "I" && [llength [net_of $o]] && [dict get $c type] eq "module"} {
        set drv ""
        foreach q [net_of $o] { if {[pin_dir $q] eq "O"} { set drv $q } }
        if {[pin_freq $o] != [pin_freq $drv]} {
          lappend errs "FREQ_HZ of $o ([pin_freq $o]) does not match its driver $drv ([pin_freq $drv])"
        }
      }
    }
    dict for {ifn info} [dict get $m intf] {
      set o /$cell/$ifn
      set hit 0
      foreach cn $conns { if {[lsearch -exact $cn $o] >= 0} { set hit 1 } }
      if {!$hit} { lappend errs "interface $o is not connected" }
    }
    if {[dict get $c ref] eq "axi_dma"} {
      foreach ch {mm2s s2mm} strm {c_m_axis_mm2s_tdata_width c_s_axis_s2mm_tdata_width} mm {c_m_axi_mm2s_data_width c_m_axi_s2mm_data_width} {
        if {[param $cell c_include_$ch] && [param $cell $strm] > [param $cell $mm]} {
          lappend errs "$cell: $ch stream width [param $cell $strm] above its memory-mapped width [param $cell $mm]"
        }
      }
      set lw [param $cell c_sg_length_width]
      if {$lw < 8 || $lw > 26} { lappend errs "$cell: c_sg_length_width $lw outside 8..26" }
    }
  }
  foreach cn $conns {
    lassign $cn a b
    lassign [intf_info $a] ma ba wa
    lassign [intf_info $b] mb bb wb
    if {$ba eq "axis" && $wa != $wb} { lappend errs "AXI4-Stream $a ($wa bits) and $b ($wb bits) differ in TDATA width" }
  }
  foreach n $nets {
    set drv ""
    foreach q $n { if {[pin_dir $q] eq "O"} { set drv $q } }
    set dw [lindex [pin_info $drv] 1 2]
    foreach q $n {
      if {$q eq $drv} continue
      set pi [lindex [pin_info $q] 1]
      set w [lindex $pi 2]
      if {[lindex $pi 1] eq "intr" ? $dw > $w : $dw != $w} { lappend errs "net of $drv: $q is $w bits, the driver $dw" }
    }
  }
  # every segment a master reaches is mapped in it
  dict for {cell c} $cells {
    foreach sp [dict keys [dict get [model $cell] spaces]] {
      foreach seg [reach /$cell/$sp] {
        set ok 0
        foreach a $addr { if {[dict get $a space] eq "/$cell/$sp" && [dict get $a seg] eq $seg} { set ok 1 } }
        if {!$ok} { lappend errs "$seg is not mapped in /$cell/$sp" }
      }
    }
  }
  if {[llength $errs]} { fail "validate_bd_design:\n  [join $errs "\n  "]" }
  set bd_state validated
  return ""
}
vstub::defcmd save_bd_design {} 0 0 { return "" }

# ---- outputs, runs, export -----------------------------------------------------------
vstub::defcmd generate_target {-force -quiet} 2 2 {
  variable bd_state
  if {[lindex $pos 0] ne "all"} { fail "generate_target: targets '[lindex $pos 0]' not modelled" }
  if {![string match *.bd [lindex $pos 1]]} { fail "generate_target: [lindex $pos 1] is not a block design" }
  if {$bd_state ne "validated"} { fail "generate_target: the block design was not validated" }
  set bd_state generated
  return ""
}
vstub::defcmd make_wrapper {!-files= -top -import -fileset=} 0 0 {
  variable files
  variable bd_state
  variable project
  variable bd
  if {![string match *.bd [dict get $opts -files]]} { fail "make_wrapper: -files is not a block design" }
  if {$bd_state ne "generated"} { fail "make_wrapper: output products not generated" }
  set w [file join [dict get $project dir] [dict get $project name].gen sources_1 bd $bd hdl ${bd}_wrapper.v]
  file mkdir [file dirname $w]
  set f [open $w w]
  puts $f "module ${bd}_wrapper ();\nendmodule"
  close $f
  if {[dict exists $opts -import]} { lappend files $w }
  return $w
}
vstub::defcmd get_runs {-quiet} 1 1 {
  variable runs
  set r [lindex $pos 0]
  if {![dict exists $runs $r]} { fail "get_runs: no run $r" }
  return $r
}
vstub::defcmd launch_runs {-jobs= -to_step= -next_step -quiet} 1 1 {
  variable runs
  variable top
  variable files
  set r [lindex $pos 0]
  if {![dict exists $runs $r]} { fail "launch_runs: no run $r" }
  if {$top eq ""} { fail "launch_runs: no top set" }
  if {![llength [module_files $top]]} { fail "launch_runs: top $top is in no project file" }
  variable include_dirs
  check_includes launch_runs $files [expr {[info exists include_dirs] ? $include_dirs : {}}]
  set step [opt $opts -to_step]
  switch -- $r {
    synth_1 {
      if {$step ne ""} { fail "launch_runs synth_1 -to_step $step not modelled" }
      dict set runs synth_1 status "synth_design Complete!"
    }
    impl_1 {
      if {[dict get $runs synth_1 status] ne "synth_design Complete!"} { fail "launch_runs impl_1: synth_1 not complete" }
      switch -- $step {
        "" { dict set runs impl_1 status "route_design Complete!" }
        write_bitstream {
          dict set runs impl_1 status "write_bitstream Complete!"
          placeholder [file join [dict get $runs impl_1 dir] $top.bit] bitstream
        }
        default { fail "launch_runs impl_1 -to_step $step not modelled" }
      }
    }
  }
  dict set runs $r progress 100%
  dict set runs $r launched 1
  return ""
}
vstub::defcmd wait_on_run {-timeout=} 1 1 {
  variable runs
  set r [lindex $pos 0]
  if {![dict exists $runs $r launched]} { fail "wait_on_run: $r was not launched" }
  return ""
}
vstub::defcmd open_run {-name=} 1 1 {
  variable runs
  variable design
  set r [lindex $pos 0]
  if {![string match *Complete!* [dict get $runs $r status]]} { fail "open_run: $r has not completed" }
  set design $r
  return $r
}
vstub::defcmd write_hw_platform {-fixed -include_bit -force !-file=} 0 0 {
  variable runs
  if {[dict exists $opts -include_bit] && [dict get $runs impl_1 status] ne "write_bitstream Complete!"} {
    fail "write_hw_platform -include_bit: no bitstream written"
  }
  if {[file extension [dict get $opts -file]] ne ".xsa"} { fail "write_hw_platform: -file must end in .xsa" }
  placeholder [dict get $opts -file] "hardware platform"
  return ""
}

# ---- Tcl 8.5 ---------------------------------------------------------------------------
proc vstub::tcl85 {} {
  foreach c {lmap try throw tailcall coroutine yield yieldto zlib} {
    if {[llength [info commands ::$c]]} { rename ::$c {} }
  }
}

# Commands recorded under a name, in order: a list of {opts pos}.
proc vstub::calls {name} {
  variable log
  set r {}
  foreach e $log { if {[lindex $e 0] eq $name} { lappend r [lrange $e 1 2] } }
  return $r
}
proc vstub::index_of {name} {
  variable log
  set i 0
  foreach e $log { if {[lindex $e 0] eq $name} { return $i }; incr i }
  return -1
}
