// Sources of elas_dense, packages first, one path a line relative to this
// file (rtl/README.md, "Source lists": format, readers, rtl.source_lists).
../common/elas_regmap_pkg.sv
../common/axil_slave.sv
../common/event_counter.sv
../common/elas_ctrl.sv
../common/axis_skid_buffer.sv
../common/line_buffer.sv
../common/window_regs.sv
../common/census.sv
../common/stereo_census.sv
../common/dsp_alu48.sv
../common/simd_add.sv
../common/xor_full_adder.sv
../common/popcount_array.sv
../common/popcount_split.sv
../common/min_tree.sv
../common/delay_ram.sv
../common/lr_check.sv
../common/median3x3.sv
dense_grid_buffer.sv
dense_cost.sv
dense_subpixel.sv
dense_median.sv
dense_core.sv
elas_dense.sv
