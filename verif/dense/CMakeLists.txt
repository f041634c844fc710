# elas_dense against the reference model: a D = 64 build (small buffers,
# MaxGridCols below MaxWidth / 4 so the cell-count check can be exercised)
# and the default D = 128 build.
set(D ${ELAS_RTL_DIR}/dense)
set(C ${ELAS_RTL_DIR}/common)
set(ELAS_DENSE_SOURCES
  ${C}/axil_slave.sv ${C}/axis_skid_buffer.sv ${C}/line_buffer.sv ${C}/window_regs.sv ${C}/census.sv
  ${C}/popcount.sv ${C}/min_tree.sv
  ${D}/dense_delay_ram.sv ${D}/dense_grid_buffer.sv ${D}/dense_cost.sv ${D}/dense_lr_check.sv
  ${D}/dense_core.sv ${D}/elas_dense.sv)
set(ELAS_DENSE_SOURCES ${ELAS_DENSE_SOURCES} PARENT_SCOPE)

# Verilator's runtime headers are not ours to keep -Wextra clean.
function(elas_dense_system_includes target)
  target_include_directories(${target} SYSTEM PRIVATE ${VERILATOR_ROOT}/include ${VERILATOR_ROOT}/include/vltstd)
endfunction()

add_executable(elas_dense_tests test_elas_dense.cpp)
target_link_libraries(elas_dense_tests PRIVATE elas_verif_common elas_catch_main)
target_compile_options(elas_dense_tests PRIVATE ${ELAS_WARNINGS})
target_compile_definitions(elas_dense_tests PRIVATE ELAS_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared")
if(TARGET elas_cv)
  target_link_libraries(elas_dense_tests PRIVATE elas_cv)
  target_compile_definitions(elas_dense_tests PRIVATE ELAS_DENSE_REAL_IMAGES)
endif()
elas_verilate(elas_dense_tests TOP elas_dense PREFIX Velas_dense64 SOURCES ${ELAS_DENSE_SOURCES}
  ARGS -Wno-UNUSEDPARAM -GNumDisp=64 -GMaxWidth=512 -GMaxHeight=511 -GMaxGridCols=64)
elas_verilate(elas_dense_tests TOP elas_dense PREFIX Velas_dense128 SOURCES ${ELAS_DENSE_SOURCES}
  ARGS -Wno-UNUSEDPARAM)
elas_dense_system_includes(elas_dense_tests)
catch_discover_tests(elas_dense_tests)

# Dense-specific blocks alone.
add_executable(elas_dense_block_tests test_dense_blocks.cpp)
target_link_libraries(elas_dense_block_tests PRIVATE elas_verif_common elas_catch_main)
target_compile_options(elas_dense_block_tests PRIVATE ${ELAS_WARNINGS})
elas_verilate(elas_dense_block_tests TOP dense_grid_buffer PREFIX Vdense_grid_buffer
  SOURCES ${D}/dense_grid_buffer.sv ARGS -GNumDisp=100 -GMaxGridCols=16)
elas_verilate(elas_dense_block_tests TOP dense_lr_check PREFIX Vdense_lr_check
  SOURCES ${D}/dense_lr_check.sv ARGS -GNumDisp=16)
elas_dense_system_includes(elas_dense_block_tests)
catch_discover_tests(elas_dense_block_tests)
