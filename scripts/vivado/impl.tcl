# Synthesis, implementation, reports, the timing check, the bitstream and
# the XSA for PetaLinux, in project mode on the block design.
# Writes OUT/reports/{utilization.rpt,utilization_hier.rpt,timing_summary.rpt},
# OUT/elas_zc706.bit, OUT/elas_zc706.xsa and OUT/summary.txt.
# Plain Tcl 8.5.

# A run must have finished its last step without error.
proc elas_viv::run_ok {run} {
  set r [get_runs $run]
  set progress [get_property PROGRESS $r]
  set status [get_property STATUS $r]
  if {$progress ne "100%" || [string match -nocase *error* $status] || [string match -nocase *fail* $status]} {
    error "$run did not complete (progress $progress, status '$status'), see [get_property DIRECTORY $r]"
  }
  log "$run: $status"
}

proc elas_viv::implement {p} {
  set out [dict get $p out]
  set jobs [dict get $p jobs]
  set reports [file join $out reports]
  file mkdir $reports
  set bd [get_files elas_bd.bd]
  generate_target all $bd
  make_wrapper -files $bd -top -import
  set_property top elas_bd_wrapper [current_fileset]
  update_compile_order -fileset sources_1

  launch_runs synth_1 -jobs $jobs
  wait_on_run synth_1
  run_ok synth_1
  launch_runs impl_1 -jobs $jobs
  wait_on_run impl_1
  run_ok impl_1

  # Reports of the routed design; no bitstream when a constraint is violated.
  open_run impl_1
  report_utilization -file [file join $reports utilization.rpt]
  report_utilization -hierarchical -file [file join $reports utilization_hier.rpt]
  set slack [timing_ok "routed design" [file join $reports timing_summary.rpt]]
  close_design

  launch_runs impl_1 -to_step write_bitstream -jobs $jobs
  wait_on_run impl_1
  run_ok impl_1
  set bit [file join [get_property DIRECTORY [get_runs impl_1]] elas_bd_wrapper.bit]
  file copy -force $bit [file join $out elas_zc706.bit]
  write_hw_platform -fixed -include_bit -force -file [file join $out elas_zc706.xsa]

  write_text [file join $out summary.txt] [format \
    "part %s\nboard part %s\nFCLK_CLK0 %s Hz (requested %s MHz)\nWNS %.3f ns\nWHS %.3f ns\nbitstream %s\nXSA %s\nreports %s\n" \
    [dict get $p part] [dict get $::elas_viv::state board_part] [dict get $::elas_viv::state fclk_hz] \
    [dict get $p clock_mhz] [lindex $slack 0] [lindex $slack 1] [file join $out elas_zc706.bit] \
    [file join $out elas_zc706.xsa] $reports]
  log "bitstream and XSA written: next, scripts/petalinux/setup-project.sh --hw $out"
}
