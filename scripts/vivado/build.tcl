# The Vivado batch flow from rtl/ to a ZC706 bitstream and an XSA for
# PetaLinux (docs/hardware.md). One entry point:
#
#   vivado -mode batch -source scripts/vivado/build.tcl -tclargs [options]
#   (or `make vivado VIVADO_ARGS="..."`)
#
# Options (-name value; scripts/hw/elas_hw.tcl has the list and the checks):
#   -part xc7z045ffg900-2   -board auto|none|<board part>   -clock_mhz 200
#   -num_disp 128 -support_window 9 -dense_window 5 -max_width 2048
#   -max_height 2047 -pairs 1|2 -dense_lut_lanes auto|0..D -out DIR
#   -flow ooc|bd|impl|all -jobs 2
#
# -flow ooc   out-of-context synthesis of each core alone (constraints/
#             elas_ooc.xdc): utilisation and timing in OUT/ooc/<core>/
# -flow bd    project OUT/project, block design, address map check,
#             generated files OUT/hw and OUT/petalinux (no synthesis)
# -flow impl  bd, then synthesis, implementation, report_utilization,
#             report_timing_summary (stops on negative slack), bitstream,
#             write_hw_platform -fixed -include_bit -> OUT/elas_zc706.xsa
# -flow all   ooc, then impl (the default)
#
# Bad options end with one line naming the option and exit status 2; a
# failed step (negative slack, a Vivado error) with exit status 1.
# Plain Tcl 8.5 (Vivado's interpreter).

set elas_viv_dir [file dirname [file normalize [info script]]]
source [file join $elas_viv_dir .. hw elas_hw.tcl]
foreach f {util.tcl ooc.tcl block_design.tcl impl.tcl} { source [file join $elas_viv_dir $f] }

proc elas_viv::main {argv} {
  if {[catch {set p [elas_hw::parse_options $argv]} msg]} {
    puts stderr "elas-vivado: $msg"
    exit 2
  }
  set out [dict get $p out]
  file mkdir $out
  elas_viv::log "part [dict get $p part], [dict get $p pairs] pair(s), clock [dict get $p clock_mhz] MHz, D [dict get $p num_disp], Ws [dict get $p support_window], Wd [dict get $p dense_window], dense LUT lanes [dict get $p dense_lut_lanes], [dict get $p max_width] x [dict get $p max_height], flow [dict get $p flow], out $out"
  set flow [dict get $p flow]
  # The XC7Z045 has 900 DSP48E1 (estimate: elas_hw::dsp_estimate).
  set dsp [elas_hw::dsp_estimate [dict get $p pairs] [dict get $p num_disp] [dict get $p dense_lut_lanes]]
  if {$dsp > 900} {
    elas_viv::log "WARNING: about $dsp DSP48E1 needed ([dict get $p pairs] pairs at D [dict get $p num_disp], [dict get $p dense_lut_lanes] dense LUT lanes, Yosys estimate), the XC7Z045 has 900: placement will fail; lower -num_disp or raise -dense_lut_lanes"
  }
  if {$flow eq "ooc" || $flow eq "all"} { elas_viv::ooc_all $p }
  if {$flow ne "ooc"} {
    elas_viv::make_project $p
    elas_viv::create_block_design $p
    elas_viv::write_generated $p
    if {$flow ne "bd"} { elas_viv::implement $p }
  }
  elas_viv::log "done: $out"
}

if {[catch {elas_viv::main $argv} msg]} {
  puts stderr "elas-vivado: ERROR: $msg"
  exit 1
}
