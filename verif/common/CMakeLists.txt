# Reusable RTL blocks (rtl/common) against their reference stages, and the
# BFMs (header-only, target elas_verif_common) used by every bench.
add_executable(elas_verif_common_tests test_common_blocks.cpp test_lr_check.cpp test_frame_guard.cpp)
target_link_libraries(elas_verif_common_tests PRIVATE elas_verif_common elas_catch_main)
# Warnings for our sources only; verilated C++ keeps its own flags.
set_source_files_properties(test_common_blocks.cpp test_lr_check.cpp test_frame_guard.cpp PROPERTIES COMPILE_OPTIONS "${ELAS_WARNINGS}")

set(C ${ELAS_RTL_DIR}/common)
elas_verilate(elas_verif_common_tests TOP axis_skid_buffer PREFIX Vskid
  SOURCES ${C}/axis_skid_buffer.sv ARGS -GDataWidth=33)
elas_verilate(elas_verif_common_tests TOP axis_frame_guard PREFIX Vframe_guard
  SOURCES ${C}/axis_skid_buffer.sv ${C}/axis_frame_guard.sv ARGS -GDataWidth=16)
elas_verilate(elas_verif_common_tests TOP axis_frame_guard PREFIX Vframe_guard_direct
  SOURCES ${C}/axis_skid_buffer.sv ${C}/axis_frame_guard.sv ARGS -GDataWidth=16 -GSkid=1'b0)
elas_verilate(elas_verif_common_tests TOP warmup_gate PREFIX Vwarmup5
  SOURCES ${C}/warmup_gate.sv ARGS -GSteps=5)
elas_verilate(elas_verif_common_tests TOP stereo_census PREFIX Vstereo_census9
  SOURCES ${C}/line_buffer.sv ${C}/window_regs.sv ${C}/census.sv ${C}/stereo_census.sv ARGS -GWindow=9 -GDepth=64)
elas_verilate(elas_verif_common_tests TOP stereo_census PREFIX Vstereo_census5
  SOURCES ${C}/line_buffer.sv ${C}/window_regs.sv ${C}/census.sv ${C}/stereo_census.sv ARGS -GWindow=5 -GDepth=32)
elas_verilate(elas_verif_common_tests TOP popcount PREFIX Vpopcount80
  SOURCES ${C}/popcount.sv ARGS -GWidth=80 -GAddLevels=2 -GUserWidth=16)
elas_verilate(elas_verif_common_tests TOP popcount PREFIX Vpopcount24
  SOURCES ${C}/popcount.sv ARGS -GWidth=24 -GAddLevels=1 -GUserWidth=16)
elas_verilate(elas_verif_common_tests TOP popcount_array PREFIX Vpopcount_array80
  SOURCES ${C}/dsp_alu48.sv ${C}/simd_add.sv ${C}/xor_full_adder.sv ${C}/popcount_array.sv ARGS -GLanes=5 -GWidth=80 -GUserWidth=16)
elas_verilate(elas_verif_common_tests TOP popcount_array PREFIX Vpopcount_array24
  SOURCES ${C}/dsp_alu48.sv ${C}/simd_add.sv ${C}/xor_full_adder.sv ${C}/popcount_array.sv ARGS -GLanes=7 -GWidth=24 -GUserWidth=16)
elas_verilate(elas_verif_common_tests TOP popcount_array PREFIX Vpopcount_array24x
  SOURCES ${C}/dsp_alu48.sv ${C}/simd_add.sv ${C}/xor_full_adder.sv ${C}/popcount_array.sv
  ARGS -GLanes=7 -GWidth=24 -GUserWidth=16 -GDspXor=1'b1)
set(PCS ${C}/dsp_alu48.sv ${C}/simd_add.sv ${C}/xor_full_adder.sv ${C}/popcount_array.sv ${C}/popcount_split.sv)
elas_verilate(elas_verif_common_tests TOP popcount_split PREFIX Vpopcount_split24
  SOURCES ${PCS} ARGS -GLanes=7 -GWidth=24 -GUserWidth=16 -GLutLanes=3)
elas_verilate(elas_verif_common_tests TOP popcount_split PREFIX Vpopcount_split24l
  SOURCES ${PCS} ARGS -GLanes=7 -GWidth=24 -GUserWidth=16 -GLutLanes=7)
elas_verilate(elas_verif_common_tests TOP tb_second_min PREFIX Vsecond_min
  SOURCES ${C}/min_tree.sv ${C}/second_min.sv ${CMAKE_CURRENT_SOURCE_DIR}/tb_second_min.sv)
elas_verilate(elas_verif_common_tests TOP min_tree PREFIX Vmin_tree100
  SOURCES ${C}/min_tree.sv ARGS -GLanes=100 -GValWidth=9 -GLevelsPerStage=3 -GTapLevel=2 -GUserWidth=16)
elas_verilate(elas_verif_common_tests TOP tb_axil_regs PREFIX Vaxil_regs
  SOURCES ${C}/axil_slave.sv ${CMAKE_CURRENT_SOURCE_DIR}/tb_axil_regs.sv)
elas_verilate(elas_verif_common_tests TOP lr_check PREFIX Vlr_check_dense16
  SOURCES ${C}/lr_check.sv ARGS -GNumDisp=16 -GCostWidth=9 -GMaxCost=279)
elas_verilate(elas_verif_common_tests TOP lr_check PREFIX Vlr_check_support32
  SOURCES ${C}/lr_check.sv ARGS -GNumDisp=32 -GCostWidth=8 -GMaxCost=80)
elas_catch_discover_tests(elas_verif_common_tests)
# Verilator's runtime headers are not -Wextra clean: include them as system headers.
target_include_directories(elas_verif_common_tests SYSTEM PRIVATE ${VERILATOR_ROOT}/include ${VERILATOR_ROOT}/include/vltstd)
