// Sources of elas_support, packages first, one path a line relative to this
// file (rtl/README.md, "Source lists": format, readers, rtl.source_lists).
../common/elas_regmap_pkg.sv
../common/axis_skid_buffer.sv
../common/axil_slave.sv
../common/event_counter.sv
../common/elas_ctrl.sv
../common/line_buffer.sv
../common/window_regs.sv
../common/census.sv
../common/stereo_census.sv
../common/popcount.sv
../common/min_tree.sv
../common/second_min.sv
../common/delay_ram.sv
../common/lr_check.sv
../common/dsp_alu48.sv
../common/simd_add.sv
../common/xor_full_adder.sv
../common/popcount_array.sv
support_matcher.sv
consistency_window.sv
redundancy_check.sv
record_packer.sv
support_core.sv
elas_support.sv
