# The Verilog-2001 wrappers of rtl/wrap (the tops Vivado's IP integrator
# instantiates) verilated with NON-default parameters: the parameters reach
# the cores (identity registers) and the streams, registers and interrupt
# pass through bit-exactly (the reference model; the dense wrapper with
# LutLanes 20 of 32, the mixed DSP/LUT Hamming lanes), with the support and
# dense benches of verif/support and verif/dense. The core sources are the
# cores' source lists (rtl/<core>/elas_<core>.f) plus the wrapper.

add_executable(elas_wrap_tests test_wrap.cpp)
target_link_libraries(elas_wrap_tests PRIVATE elas_verif_common elas_catch_main Threads::Threads)
target_include_directories(elas_wrap_tests PRIVATE ${CMAKE_SOURCE_DIR}/verif/support ${CMAKE_SOURCE_DIR}/verif/dense)
target_include_directories(elas_wrap_tests SYSTEM PRIVATE ${VERILATOR_ROOT}/include ${VERILATOR_ROOT}/include/vltstd)
set_source_files_properties(test_wrap.cpp PROPERTIES COMPILE_OPTIONS "${ELAS_WARNINGS}")
# Keep in step with the constants at the top of test_wrap.cpp.
elas_verilate(elas_wrap_tests TOP elas_support_wrap PREFIX Vsupport_wrap
  SOURCES ${ELAS_SUPPORT_RTL} ${ELAS_RTL_DIR}/wrap/elas_support_wrap.v
  ARGS -GMaxWidth=64 -GMaxHeight=40 -GNumDisp=32 -GSupportWindow=7 -GInconWin=3 -GRedunDistMax=5)
elas_verilate(elas_wrap_tests TOP elas_dense_wrap PREFIX Vdense_wrap
  SOURCES ${ELAS_DENSE_RTL} ${ELAS_RTL_DIR}/wrap/elas_dense_wrap.v
  ARGS -GMaxWidth=128 -GMaxHeight=50 -GNumDisp=32 -GDenseWindow=3 -GMaxGridCols=20 -GMaxPlaneRadius=5 -GLutLanes=20)
elas_catch_discover_tests(elas_wrap_tests)
