# Runs scripts/vivado/build.tcl in plain tclsh against the Vivado stub, then
# (with -check) the structural checks of check-bd.tcl.
# Usage: tclsh run-vivado-stub.tcl [-script DIR] [-board-parts LIST]
#            [-wns NS] [-whs NS] [-check 0|1] -- <build.tcl options>
#   -script DIR: run DIR/build.tcl instead of scripts/vivado/build.tcl (the
#                mutation test runs a mutated copy).
# Exit status: that of the flow (2 bad option, 1 failed step), else 1 when a
# check fails, 0 when everything holds.

set here [file dirname [file normalize [info script]]]
source [file join $here vivado_stub.tcl]

set script [file join $here .. vivado]
set check 1
while {[llength $argv] && [lindex $argv 0] ne "--"} {
  set argv [lassign $argv flag value]
  switch -- $flag {
    -script      { set script [file normalize $value] }
    -board-parts { dict set vstub::config board_parts $value }
    -wns         { dict set vstub::config wns $value }
    -whs         { dict set vstub::config whs $value }
    -check       { set check $value }
    default      { puts stderr "run-vivado-stub: unknown option $flag"; exit 2 }
  }
}
set argv [lrange $argv 1 end]
set build_args $argv

vstub::tcl85
source [file join $script build.tcl]

if {$check} {
  source [file join $here check-bd.tcl]
  exit [check_bd::run $build_args]
}
exit 0
