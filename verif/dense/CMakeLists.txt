# elas_dense against the reference model. Two models in one library
# (elas_vdense, also linked by elas-rtl-bench): D = 64 with small buffers
# (MaxWidth 512, MaxGridCols 64 < MaxWidth / 4 so that the cell-count check
# can be exercised) and D = 128 at the synthesis defaults. Plus the
# dense-specific block (the grid buffer) alone.
set(D ${ELAS_RTL_DIR}/dense)
set(C ${ELAS_RTL_DIR}/common)
# ELAS_DENSE_RTL: rtl/dense/elas_dense.f (verif/CMakeLists.txt).

add_library(elas_vdense STATIC ${CMAKE_CURRENT_SOURCE_DIR}/dense_models.cpp)
target_link_libraries(elas_vdense PUBLIC elas_verif_common Threads::Threads)
target_include_directories(elas_vdense PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(elas_vdense SYSTEM PUBLIC ${VERILATOR_ROOT}/include ${VERILATOR_ROOT}/include/vltstd)
elas_verilate(elas_vdense TOP elas_dense PREFIX Velas_dense64 SOURCES ${ELAS_DENSE_RTL}
  ARGS -GNumDisp=64 -GMaxWidth=512 -GMaxHeight=511 -GMaxGridCols=64)
elas_verilate(elas_vdense TOP elas_dense PREFIX Velas_dense128 SOURCES ${ELAS_DENSE_RTL})

add_executable(elas_dense_tests test_elas_dense.cpp)
target_link_libraries(elas_dense_tests PRIVATE elas_vdense elas_catch_main)
set_source_files_properties(test_elas_dense.cpp PROPERTIES COMPILE_OPTIONS "${ELAS_WARNINGS}")
target_compile_definitions(elas_dense_tests PRIVATE ELAS_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared")
if(TARGET elas_cv)
  target_link_libraries(elas_dense_tests PRIVATE elas_cv)
  target_compile_definitions(elas_dense_tests PRIVATE ELAS_DENSE_REAL_IMAGES)
endif()
# The largest NumDisp SPEC §10 allows, built as it fits one pair on the
# XC7Z045 (the first adder level of 192 of the 256 Hamming lanes in LUTs,
# docs/hardware-resources.md): its own model in the test program only.
elas_verilate(elas_dense_tests TOP elas_dense PREFIX Velas_dense256 SOURCES ${ELAS_DENSE_RTL}
  ARGS -GNumDisp=256 -GLutLanes=192)
# [long] cases (20,000-frame stress) carry the ctest label `long`: `make
# test` leaves them out, `make test-long` runs them.
elas_catch_discover_tests(elas_dense_tests TEST_SPEC "~[long]")
elas_catch_discover_tests(elas_dense_tests TEST_SPEC "[long]" TEST_PREFIX "long: " PROPERTIES LABELS long)

add_executable(elas_dense_block_tests test_dense_blocks.cpp)
target_link_libraries(elas_dense_block_tests PRIVATE elas_verif_common elas_catch_main)
target_include_directories(elas_dense_block_tests SYSTEM PRIVATE ${VERILATOR_ROOT}/include ${VERILATOR_ROOT}/include/vltstd)
set_source_files_properties(test_dense_blocks.cpp PROPERTIES COMPILE_OPTIONS "${ELAS_WARNINGS}")
elas_verilate(elas_dense_block_tests TOP dense_grid_buffer PREFIX Vdense_grid_buffer
  SOURCES ${C}/axis_skid_buffer.sv ${C}/axis_frame_guard.sv ${D}/dense_grid_buffer.sv ARGS -GNumDisp=100 -GMaxGridCols=16)
elas_verilate(elas_dense_block_tests TOP dense_subpixel PREFIX Vdense_subpixel
  SOURCES ${D}/dense_subpixel.sv ARGS -GNumDisp=32 -GCostDelay=5)
elas_verilate(elas_dense_block_tests TOP median3x3 PREFIX Vmedian3x3
  SOURCES ${C}/median3x3.sv ARGS -GDataWidth=8 -GUserWidth=16)
elas_catch_discover_tests(elas_dense_block_tests)
