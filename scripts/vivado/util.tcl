# Helpers of the Vivado flow: logging, RTL source lists, IP lookup by name,
# the timing check. Plain Tcl 8.5.

namespace eval elas_viv {}

proc elas_viv::log {msg} { puts "elas-vivado: $msg" }

# SystemVerilog sources of a core (packages first) from its source list
# rtl/<kind>/elas_<kind>.f (one path a line relative to the list, `//`
# comments; the list Verilator, lint and Yosys read) and its Verilog wrapper.
# kind: support or dense.
proc elas_viv::core_sources {kind} {
  set rtl [file join $elas_hw::root rtl]
  set list [file join $rtl $kind elas_${kind}.f]
  set fh [open $list r]
  set text [read $fh]
  close $fh
  set srcs {}
  foreach line [split $text "\n"] {
    regsub {//.*$} $line {} line
    set line [string trim $line]
    if {$line eq ""} { continue }
    set f [file normalize [file join $rtl $kind $line]]
    if {![file exists $f]} { error "$list: $line: no such file" }
    lappend srcs $f
  }
  return [list $srcs [file join $rtl wrap elas_${kind}_wrap.v]]
}

# The include directory of the RTL (rtl/common: elas_assert.svh).
proc elas_viv::include_dir {} { return [file join $elas_hw::root rtl common] }

# Every source of both cores: {sv_files v_files}.
proc elas_viv::all_sources {} {
  set sv {}
  foreach kind {support dense} {
    foreach f [lindex [core_sources $kind] 0] { if {[lsearch -exact $sv $f] < 0} { lappend sv $f } }
  }
  set v [lsort [glob -directory [file join $elas_hw::root rtl wrap] *_wrap.v]]
  return [list $sv $v]
}

# The newest VLNV of a Xilinx IP by name (versions are not pinned).
proc elas_viv::ipdef {name} {
  set defs [get_ipdefs -all xilinx.com:ip:${name}:*]
  if {[llength $defs] == 0} { error "IP xilinx.com:ip:$name not in the IP catalog" }
  return [lindex [lsort -dictionary $defs] end]
}

# Worst setup and hold slack of the open design; errors when a constraint
# is violated or nothing is constrained. Writes the timing summary first.
proc elas_viv::timing_ok {what report} {
  report_timing_summary -max_paths 10 -report_unconstrained -file $report
  set setup [get_timing_paths -max_paths 1 -nworst 1 -setup]
  set hold [get_timing_paths -max_paths 1 -nworst 1 -hold]
  if {$setup eq "" || $hold eq ""} { error "$what: no timed paths (is the clock constrained?), see $report" }
  set wns [get_property SLACK $setup]
  set whs [get_property SLACK $hold]
  foreach v [list $wns $whs] {
    if {![string is double -strict $v] || [string match -nocase *inf* $v]} {
      error "$what: worst slack '$v' is not a number (unconstrained paths?), see $report"
    }
  }
  log [format "%s: WNS %.3f ns, WHS %.3f ns (%s)" $what $wns $whs $report]
  if {$wns < 0 || $whs < 0} {
    error [format "%s: timing not met (WNS %.3f ns, WHS %.3f ns), see %s" $what $wns $whs $report]
  }
  return [list $wns $whs]
}

proc elas_viv::write_text {path text} {
  file mkdir [file dirname $path]
  set f [open $path w]
  puts -nonewline $f $text
  close $f
}
