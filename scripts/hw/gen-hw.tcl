# gen-hw: writes the generated hardware files (address map JSON, C++ header,
# device-tree fragment, kernel config fragment) for a set of options.
# Usage: tclsh scripts/hw/gen-hw.tcl [options] -out DIR
#          writes DIR/hw/{address_map.json,elas_hw_map.hpp} and
#          DIR/petalinux/{system-user.dtsi,elas-kernel.cfg}
#        tclsh scripts/hw/gen-hw.tcl --committed [--check]
#          the committed defaults (one pair, default parameters):
#          scripts/hw/{address_map.json,elas_hw_map.hpp} and
#          scripts/petalinux/{system-user.dtsi,elas-kernel.cfg};
#          --check compares instead of writing (ctest hw.generated_current).
# Same options as scripts/vivado/build.tcl (the Vivado-only ones are ignored).
# `make hw-files` runs the --committed form.
source [file join [file dirname [info script]] elas_hw.tcl]
set committed 0
set check 0
while {[string match --* [lindex $argv 0]]} {
  switch -- [lindex $argv 0] {
    --committed { set committed 1 }
    --check     { set check 1 }
    default     { puts stderr "gen-hw: unknown flag [lindex $argv 0]"; exit 2 }
  }
  set argv [lrange $argv 1 end]
}
if {$committed && [llength $argv]} { puts stderr "gen-hw: --committed takes no options (the defaults)"; exit 2 }
if {$check && !$committed} { puts stderr "gen-hw: --check needs --committed"; exit 2 }
if {[catch {set p [elas_hw::parse_options $argv]} msg]} {
  puts stderr "gen-hw: $msg"
  exit 2
}
if {!$committed} {
  foreach f [elas_hw::write_all $p [dict get $p out]] { puts "gen-hw: wrote $f" }
  exit 0
}
set stale 0
foreach {path text} [elas_hw::generated_files $p [file join $elas_hw::root scripts hw] \
                                               [file join $elas_hw::root scripts petalinux]] {
  if {$check} {
    set old ""
    if {[file isfile $path]} { set f [open $path r]; set old [read $f]; close $f }
    if {$old ne $text} { puts "gen-hw: $path is not what scripts/hw/elas_hw.tcl generates (run make hw-files)"; set stale 1 }
  } else {
    elas_hw::write_file $path $text
    puts "gen-hw: wrote $path"
  }
}
if {$check && !$stale} { puts "gen-hw: the committed generated files are current" }
exit $stale
