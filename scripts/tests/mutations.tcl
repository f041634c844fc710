# Deliberate mistakes in copies of the flow must be caught: each mutation
# edits one line of a copy of scripts/vivado, scripts/hw or rtl/wrap (the
# line must still exist exactly once, else the test itself fails and must be
# updated), runs the stub flow on the copy and expects a failure with a
# given exit status and message. Bad command-line options and negative
# slack are in the same table.
# Usage: tclsh mutations.tcl [WORKDIR]

set here [file dirname [file normalize [info script]]]
set root [file normalize [file join $here .. ..]]
set work [expr {[llength $argv] ? [file normalize [lindex $argv 0]] : [file join [pwd] mutations]}]

# name  file (relative to the repo)  old  new  {runner options}  {flow options}  exit  message (regexp)
set mutations {
  command-name-typo scripts/vivado/block_design.tcl
    {create_bd_cell -type ip -vlnv [ipdef proc_sys_reset] elas_rst}
    {create_bd_cel -type ip -vlnv [ipdef proc_sys_reset] elas_rst}
    {} {-flow bd} 1 {invalid command name "create_bd_cel"}
  missing-argument scripts/vivado/block_design.tcl
    {create_bd_cell -type ip -vlnv [ipdef proc_sys_reset] elas_rst}
    {create_bd_cell -vlnv [ipdef proc_sys_reset] elas_rst}
    {} {-flow bd} 1 {create_bd_cell: missing required option -type}
  missing-value scripts/vivado/impl.tcl
    {write_hw_platform -fixed -include_bit -force -file [file join $out elas_zc706.xsa]}
    {write_hw_platform -fixed -include_bit -force -file}
    {} {-flow impl} 1 {write_hw_platform: option -file needs a value}
  dma-property-typo scripts/vivado/block_design.tcl
    {CONFIG.c_sg_length_width 26}
    {CONFIG.c_sg_lenght_width 26}
    {} {-flow bd} 1 {has no parameter c_sg_lenght_width}
  dma-length-width scripts/vivado/block_design.tcl
    {CONFIG.c_sg_length_width 26}
    {CONFIG.c_sg_length_width 14}
    {} {-flow bd} 1 {FAIL DMAs.*c_sg_length_width is 14}
  dma-scatter-gather scripts/vivado/block_design.tcl
    {CONFIG.c_include_sg 0}
    {CONFIG.c_include_sg 1}
    {} {-flow bd} 1 {M_AXI_SG is not connected}
  pin-name-typo scripts/vivado/block_design.tcl
    {intf elas_dma_dense$k/M_AXIS_MM2S elas_dense$k/s_axis_pix}
    {intf elas_dma_dense$k/M_AXIS_MM2S elas_dense$k/s_axis_pixel}
    {} {-flow bd} 1 {no object matches 'elas_dense0/s_axis_pixel'.*an empty object}
  dense-stream-width scripts/vivado/block_design.tcl
    {dma_dense   { set mm2s 32; set s2mm 16 }}
    {dma_dense   { set mm2s 32; set s2mm 32 }}
    {} {-flow bd} 1 {differ in TDATA width}
  grid-stream-width scripts/vivado/block_design.tcl
    {dma_grid    { set mm2s 64; set s2mm 0 }}
    {dma_grid    { set mm2s 32; set s2mm 0 }}
    {} {-flow bd} 1 {differ in TDATA width}
  irq-order scripts/hw/elas_hw.tcl
    {5 elas_dma_support$k mm2s_introut  ""}
    {5 elas_dma_support$k s2mm_introut  ""}
    {} {-flow bd} 1 {FAIL IRQ concat}
  irq-concat-size scripts/vivado/block_design.tcl
    {set_property CONFIG.NUM_PORTS $n_irq $concat}
    {set_property CONFIG.NUM_PORTS [expr {$n_irq + 1}] $concat}
    {} {-flow bd} 1 {elas_irq/In7 \(data input\) is not connected}
  address-moved scripts/vivado/block_design.tcl
    {assign_bd_address -offset [elas_hw::hex [dict get $d base]]}
    {assign_bd_address -offset [elas_hw::hex [expr {[dict get $d base] + 0x100000}]]}
    {} {-flow bd} 1 {the address map says}
  address-unaligned scripts/vivado/block_design.tcl
    {assign_bd_address -offset [elas_hw::hex [dict get $d base]]}
    {assign_bd_address -offset [elas_hw::hex [expr {[dict get $d base] + 0x1000}]]}
    {} {-flow bd} 1 {is not aligned to its range}
  dma-data-unmapped scripts/vivado/block_design.tcl
    {set spaces [expr {[dict get $d kind] eq "dma_grid" ? {Data_MM2S} : {Data_MM2S Data_S2MM}}]}
    {set spaces {}}
    {} {-flow bd} 1 {HP._DDR_LOWOCM is not mapped in /elas_dma_}
  hp-port-not-enabled scripts/vivado/block_design.tcl
    {lappend cfg CONFIG.PCW_USE_S_AXI_HP$n 1 CONFIG.PCW_S_AXI_HP${n}_DATA_WIDTH 64}
    {if {$n} { lappend cfg CONFIG.PCW_USE_S_AXI_HP$n 1 CONFIG.PCW_S_AXI_HP${n}_DATA_WIDTH 64 }}
    {} {-flow bd} 1 {no object matches 'ps7/S_AXI_HP0'}
  core-clock-unconnected scripts/vivado/block_design.tcl
    {support_core - dense_core { lappend clk $name/clk_i; lappend rstn $name/rst_ni }}
    {support_core - dense_core { lappend rstn $name/rst_ni }}
    {} {-flow bd} 1 {elas_support0/clk_i \(clk input\) is not connected}
  core-clock-frequency scripts/vivado/block_design.tcl
    {set_property CONFIG.FREQ_HZ $freq_hz [get_bd_pins $name/clk_i]}
    {set_property CONFIG.FREQ_HZ 200000000 [get_bd_pins $name/clk_i]}
    {} {-flow bd -clock_mhz 150} 1 {FREQ_HZ of /elas_support0/clk_i \(200000000\) does not match}
  clock-option-lost scripts/vivado/block_design.tcl
    {CONFIG.PCW_FPGA0_PERIPHERAL_FREQMHZ [dict get $p clock_mhz]}
    {CONFIG.PCW_FPGA0_PERIPHERAL_FREQMHZ 200}
    {} {-flow bd -clock_mhz 125} 1 {FAIL options.*PCW_FPGA0_PERIPHERAL_FREQMHZ 200, -clock_mhz 125}
  core-parameter-lost scripts/hw/elas_hw.tcl
    {return [concat $common [list SupportWindow [dict get $p support_window] InconWin 4 RedunDistMax 8]]}
    {return [concat $common [list InconWin 4 RedunDistMax 8]]}
    {} {-support_window 11} 1 {elas_support0 CONFIG.SupportWindow 9, -support_window 11}
  ooc-period-ignored scripts/vivado/ooc.tcl
    {if {$period eq "5.000"} { return $xdc }}
    {return $xdc}
    {} {-flow ooc -clock_mhz 150} 1 {period 5.000 .* expected 6.667}
  ooc-systemverilog-as-verilog scripts/vivado/ooc.tcl
    {read_verilog -sv [lindex $srcs 0]}
    {read_verilog [lindex $srcs 0]}
    {} {-flow ooc} 1 {read without -sv}
  ooc-include-dir-lost scripts/vivado/ooc.tcl
    {-include_dirs [include_dir] {*}$generics}
    {{*}$generics}
    {} {-flow ooc} 1 {includes elas_assert.svh, found in no include directory}
  bd-include-dir-lost scripts/vivado/block_design.tcl
    {set_property include_dirs [include_dir] [current_fileset]}
    {}
    {} {-flow impl} 1 {includes elas_assert.svh, found in no include directory}
  output-outside-out scripts/vivado/impl.tcl
    {-file [file join $out elas_zc706.xsa]}
    {-file elas_zc706.xsa}
    {} {-flow impl} 1 {written outside -out}
  no-timing-check scripts/vivado/impl.tcl
    {set slack [timing_ok "routed design" [file join $reports timing_summary.rpt]]}
    {set slack {0 0}}
    {} {-flow impl} 1 {'get_timing_paths' missing or out of order}
  tcl86-only scripts/vivado/util.tcl
    {set v [lsort [glob -directory [file join $elas_hw::root rtl wrap] *_wrap.v]]}
    {set v [lmap f [lsort [glob -directory [file join $elas_hw::root rtl wrap] *_wrap.v]] {set f}]}
    {} {-flow bd} 1 {invalid command name "lmap"}
  wrapper-busif rtl/wrap/elas_support_wrap.v
    {ASSOCIATED_BUSIF s_axi:s_axis_pix:m_axis_sup,}
    {ASSOCIATED_BUSIF s_axi:s_axis_pix,}
    {} {-flow bd} 1 {bus interface m_axis_sup has no clock}
  wrapper-reset-polarity rtl/wrap/elas_dense_wrap.v
    {"XIL_INTERFACENAME rst_ni, POLARITY ACTIVE_LOW"}
    {"XIL_INTERFACENAME rst_ni"}
    {} {-flow bd} 1 {reset rst_ni has no POLARITY}
  wrapper-stream-width rtl/wrap/elas_dense_wrap.v
    {output wire [15:0] m_axis_disp_tdata,}
    {output wire [31:0] m_axis_disp_tdata,}
    {} {-flow bd} 1 {differ in TDATA width}
  negative-setup-slack {} {} {} {-wns -0.021} {-flow impl} 1 {routed design: timing not met \(WNS -0.021}
  negative-hold-slack {} {} {} {-whs -0.004} {-flow impl} 1 {routed design: timing not met .*WHS -0.004}
  negative-ooc-slack {} {} {} {-wns -0.3} {-flow ooc} 1 {elas_support out of context: timing not met}
  unconstrained-slack {} {} {} {-wns inf} {-flow ooc} 1 {worst slack 'inf' is not a number}
  option-pairs {} {} {} {} {-pairs 3} 2 {option -pairs: '3' is not 1 or 2}
  option-window {} {} {} {} {-support_window 8} 2 {option -support_window: 8 is not odd}
  option-width {} {} {} {} {-max_width 1000} 2 {option -max_width: 1000 is not a power of two}
  option-unknown {} {} {} {} {-pair 2} 2 {unknown option '-pair'}
  option-value {} {} {} {} {-clock_mhz} 2 {option -clock_mhz: missing value}
  option-board {} {} {} {} {-board xilinx.com:zc702:part0:1.4 -flow bd} 1 {board part 'xilinx.com:zc702:part0:1.4' is not installed}
}

proc copy_tree {root dst} {
  file delete -force $dst
  file mkdir [file join $dst scripts] [file join $dst rtl]
  file copy [file join $root scripts vivado] [file join $root scripts hw] [file join $dst scripts]
  file copy [file join $root rtl wrap] [file join $dst rtl]
  foreach d {common support dense} { file link -symbolic [file join $dst rtl $d] [file join $root rtl $d] }
  file link -symbolic [file join $dst constraints] [file join $root constraints]
}

proc mutate {path old new} {
  set f [open $path r]
  set text [read $f]
  close $f
  set n 0
  set at -1
  while {[set at [string first $old $text [expr {$at + 1}]]] >= 0} { incr n }
  if {$n != 1} { return "the line to mutate occurs $n times in $path (expected once): update the mutation" }
  set at [string first $old $text]
  set text [string replace $text $at [expr {$at + [string length $old] - 1}] $new]
  set f [open $path w]
  puts -nonewline $f $text
  close $f
  return ""
}

set failed 0
set count 0
foreach {name file old new ropts fopts status msg} $mutations {
  incr count
  set dir [file join $work $name]
  copy_tree $root $dir
  if {$file ne ""} {
    set err [mutate [file join $dir $file] $old $new]
    if {$err ne ""} { puts "mutations: FAIL $name: $err"; incr failed; continue }
  }
  set cmd [list [info nameofexecutable] [file join $here run-vivado-stub.tcl] -script [file join $dir scripts vivado] \
    -board-parts {} {*}$ropts -- -out [file join $dir out] {*}$fopts]
  set cwd [pwd]
  cd $dir
  set rc 0
  if {[catch {exec {*}$cmd 2>@1} output opts]} {
    set code [dict get $opts -errorcode]
    set rc [expr {[lindex $code 0] eq "CHILDSTATUS" ? [lindex $code 2] : -1}]
  }
  cd $cwd
  if {$rc != $status} {
    puts "mutations: FAIL $name: exit status $rc, expected $status"
    puts [join [lrange [split $output \n] end-8 end] \n]
    incr failed
  } elseif {![regexp -- $msg $output]} {
    puts "mutations: FAIL $name: exit status $rc but no message matching {$msg}:"
    puts [join [lrange [split $output \n] end-8 end] \n]
    incr failed
  } else {
    set line ""
    foreach l [split $output \n] { if {[regexp -- $msg $l]} { set line [string trim $l]; break } }
    if {$line eq ""} { set line [lindex [regexp -inline -- $msg $output] 0] }
    puts "mutations: ok   $name (exit $rc: [string range [lindex [split $line \n] 0] 0 110])"
  }
}
puts "mutations: [expr {$count - $failed}] of $count caught as expected"
exit [expr {$failed ? 1 : 0}]
