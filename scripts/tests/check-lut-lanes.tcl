# ctest hw.vivado_stub.dual_lut_lanes_auto: -dense_lut_lanes auto picks the
# builds docs/hardware-resources.md measured to fit (0 lanes for one pair at
# D <= 192, 96 for the dual build at D = 128, 192 for one pair at D = 256),
# their DSP estimate is within the XC7Z045's 900, and bad values are refused.
source [file join [file dirname [file normalize [info script]]] .. hw elas_hw.tcl]
set fail 0
proc expect {args want} {
  global fail
  set p [elas_hw::parse_options $args]
  set got [dict get $p dense_lut_lanes]
  set dsp [elas_hw::dsp_estimate [dict get $p pairs] [dict get $p num_disp] $got]
  if {$got != $want || $dsp > 900} {
    puts "lut lanes: {$args}: $got lanes, $dsp DSP (want $want lanes, <= 900 DSP)"; set fail 1
  } else {
    puts "lut lanes: {$args}: $got lanes, about $dsp DSP"
  }
}
expect {} 0
expect {-num_disp 192} 0
expect {-pairs 2 -num_disp 96} 0
expect {-pairs 2} 96
expect {-num_disp 256} 192
expect {-num_disp 256 -dense_lut_lanes 256} 256
foreach bad {{-dense_lut_lanes 129} {-dense_lut_lanes -1} {-dense_lut_lanes x}} {
  if {![catch {elas_hw::parse_options $bad} msg]} {
    puts "lut lanes: {$bad} accepted"; set fail 1
  } elseif {![string match "option -dense_lut_lanes:*" $msg]} {
    puts "lut lanes: {$bad}: message '$msg' does not name the option"; set fail 1
  } else {
    puts "lut lanes: {$bad} refused: $msg"
  }
}
exit $fail
