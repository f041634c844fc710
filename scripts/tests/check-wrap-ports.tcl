# The Verilog wrappers (rtl/wrap/<core>_wrap.v) must pass every parameter
# and port of their SystemVerilog core through unchanged: same parameter
# names and defaults in the same order, same ports (name, direction,
# width), every one connected by name in the instance. The only extra ports
# allowed are the constant TKEEP outputs of the master streams.
# Usage: tclsh check-wrap-ports.tcl CORE.sv WRAP.v ; exit 1 on a difference.

proc slurp {p} { set f [open $p r]; set t [read $f]; close $f; return $t }
proc strip_comments {t} { regsub -all {//[^\n]*} $t "" t; regsub -all {/\*.*?\*/} $t "" t; return $t }
# The module header: from "module NAME" to the ");" that closes the ports.
proc header {t} {
  if {![regexp {module\s+(\w+)\s*#\s*\((.*?)\)\s*\((.*?)\);} $t -> name params ports]} { error "no module header" }
  return [list $name $params $ports]
}
proc params {text} {
  set r {}
  foreach {all name def} [regexp -all -inline {parameter\s+(?:int\s+unsigned\s+|integer\s+)?(\w+)\s*=\s*([^,]+)} $text] {
    lappend r $name [string map {" " ""} [string trim $def]]
  }
  return $r
}
proc ports {text} {
  set r {}
  foreach {all dir width name} [regexp -all -inline {(input|output)\s+(?:logic|wire)\s*(\[[^\]]*\])?\s*(\w+)} $text] {
    lappend r $name [list $dir [string map {" " ""} $width]]
  }
  return $r
}

lassign $argv core wrap
set ct [strip_comments [slurp $core]]
set wt [strip_comments [slurp $wrap]]
lassign [header $ct] cname cparams cports
lassign [header $wt] wname wparams wports
set errs {}
if {$wname ne "${cname}_wrap"} { lappend errs "wrapper module $wname is not ${cname}_wrap" }
set cp [params $cparams]
set wp [params $wparams]
if {$cp ne $wp} { lappend errs "parameters differ:\n    core    $cp\n    wrapper $wp" }
set cpo [ports $cports]
set wpo [ports $wports]
dict for {n d} $cpo {
  if {![dict exists $wpo $n]} { lappend errs "core port $n missing in the wrapper" } elseif {[dict get $wpo $n] ne $d} {
    lappend errs "port $n: core {$d}, wrapper {[dict get $wpo $n]}"
  }
}
dict for {n d} $wpo {
  if {![dict exists $cpo $n] && ![regexp {^m_axis_\w+_tkeep$} $n]} { lappend errs "wrapper port $n is not a core port" }
}
# the instance: #(.P(P) ...) and (.port(port) ...)
if {![regexp "$cname\\s*#\\s*\\((.*?)\\)\\s*u_core\\s*\\((.*?)\\);" $wt -> iparams iports]} {
  lappend errs "no instance '$cname #(...) u_core (...)' in the wrapper"
} else {
  foreach {n def} $cp { if {![regexp "\\.$n\\s*\\(\\s*$n\\s*\\)" $iparams]} { lappend errs "parameter $n not passed as .${n}(${n})" } }
  dict for {n d} $cpo { if {![regexp "\\.$n\\s*\\(\\s*$n\\s*\\)" $iports]} { lappend errs "port $n not connected as .${n}(${n})" } }
}
if {![llength $cp] || ![dict size $cpo]} { lappend errs "nothing parsed from $core" }
if {[llength $errs]} {
  puts "check-wrap-ports: $wname differs from $cname:"
  foreach e $errs { puts "  $e" }
  exit 1
}
puts "check-wrap-ports: $wname passes [expr {[llength $cp] / 2}] parameters and [dict size $cpo] ports of $cname through"
