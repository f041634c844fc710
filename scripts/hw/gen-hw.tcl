# gen-hw: writes the generated hardware files (address map JSON, C++ header,
# device-tree fragment, kernel config fragment) for a set of options.
# Usage: tclsh scripts/hw/gen-hw.tcl [-pairs 1|2] [-max_width N] ... -out DIR
#   writes DIR/hw/{address_map.json,elas_hw_map.hpp} and
#   DIR/petalinux/{system-user.dtsi,elas-kernel.cfg}.
# `make hw-files` regenerates the committed defaults in scripts/hw/generated.
# Same options as scripts/vivado/build.tcl (the Vivado-only ones are ignored).
source [file join [file dirname [info script]] elas_hw.tcl]
if {[catch {set p [elas_hw::parse_options $argv]} msg]} {
  puts stderr "gen-hw: $msg"
  exit 2
}
foreach f [elas_hw::write_all $p [dict get $p out]] { puts "gen-hw: wrote $f" }
