# Out-of-context synthesis of each core alone, through its Verilog wrapper
# (the top IP integrator instantiates), with the clock of
# constraints/elas_ooc.xdc: the quick route to utilisation and timing
# figures (minutes, not the hour of the full flow). Non-project mode.
# Writes OUT/ooc/<core>/{utilization.rpt,utilization_hier.rpt,timing.rpt,
# <core>.dcp}. Post-synthesis timing is an estimate; a negative slack here
# stops the flow because routing only makes it worse.

# The OOC clock constraint for the requested clock: constraints/elas_ooc.xdc
# itself at its 5 ns period, otherwise a copy in OUT/ooc with the period
# replaced.
proc elas_viv::ooc_xdc {p} {
  set xdc [file join $elas_hw::root constraints elas_ooc.xdc]
  set period [format %.3f [expr {1000.0 / [dict get $p clock_mhz]}]]
  if {$period eq "5.000"} { return $xdc }
  set f [open $xdc r]
  set text [read $f]
  close $f
  if {[regsub -all -- {-period 5\.000} $text "-period $period" text] != 1} {
    error "constraints/elas_ooc.xdc: expected exactly one '-period 5.000'"
  }
  set path [file join [dict get $p out] ooc elas_ooc_${period}ns.xdc]
  write_text $path $text
  return $path
}

proc elas_viv::ooc_core {p kind} {
  set core elas_$kind
  set dir [file join [dict get $p out] ooc $core]
  file mkdir $dir
  set srcs [core_sources $kind]
  set generics {}
  foreach {name value} [elas_hw::core_params $p $kind] { lappend generics -generic $name=$value }
  log "out-of-context synthesis of $core ([join [elas_hw::core_params $p $kind] { }])"
  create_project -in_memory -part [dict get $p part]
  read_verilog -sv [lindex $srcs 0]
  read_verilog [lindex $srcs 1]
  read_xdc -mode out_of_context [ooc_xdc $p]
  synth_design -top ${core}_wrap -part [dict get $p part] -mode out_of_context \
    -include_dirs [include_dir] {*}$generics
  report_utilization -file [file join $dir utilization.rpt]
  report_utilization -hierarchical -file [file join $dir utilization_hier.rpt]
  set slack [timing_ok "$core out of context" [file join $dir timing.rpt]]
  write_checkpoint -force [file join $dir $core.dcp]
  close_project
  return $slack
}

proc elas_viv::ooc_all {p} {
  foreach kind {support dense} { ooc_core $p $kind }
}
