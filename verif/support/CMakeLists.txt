# elas_support against the reference model. Two models: D = 64 with small
# buffers (most tests, WIDTH = MaxWidth = 128) and D = 128 at the synthesis
# defaults (MaxWidth 2048), which elas-rtl-bench reuses (one compile).
set(C ${ELAS_RTL_DIR}/common)
set(S ${ELAS_RTL_DIR}/support)
# ELAS_SUPPORT_RTL: rtl/support/elas_support.f (verif/CMakeLists.txt).

add_library(elas_vsupport STATIC ${CMAKE_CURRENT_SOURCE_DIR}/support_models.cpp)
target_link_libraries(elas_vsupport PUBLIC elas_verif_common Threads::Threads)
target_include_directories(elas_vsupport PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(elas_vsupport SYSTEM PUBLIC ${VERILATOR_ROOT}/include ${VERILATOR_ROOT}/include/vltstd)
elas_verilate(elas_vsupport TOP elas_support PREFIX Vsupport64 SOURCES ${ELAS_SUPPORT_RTL}
  ARGS -GNumDisp=64 -GMaxWidth=128 -GMaxHeight=128)
elas_verilate(elas_vsupport TOP elas_support PREFIX Vsupport128 SOURCES ${ELAS_SUPPORT_RTL}
  ARGS -GNumDisp=128 -GMaxWidth=2048 -GMaxHeight=2047)
elas_verilate(elas_vsupport TOP tb_support_filter PREFIX Vsupport_filter
  SOURCES ${C}/line_buffer.sv ${C}/window_regs.sv ${C}/popcount.sv ${S}/consistency_window.sv
  ${S}/redundancy_check.sv ${CMAKE_CURRENT_SOURCE_DIR}/tb_support_filter.sv)

add_executable(elas_support_tests test_support.cpp test_support_filter.cpp)
target_link_libraries(elas_support_tests PRIVATE elas_vsupport elas_catch_main)
# The largest frame and the trailer's saturation: D = 16, MaxWidth 512,
# MaxHeight 4095 (a 512 x 4095 frame has more than 0xFFFFF positions; the
# line buffers' address logic is MaxWidth's, the same at every width).
elas_verilate(elas_support_tests TOP elas_support PREFIX Vsupport16 SOURCES ${ELAS_SUPPORT_RTL}
  ARGS -GNumDisp=16 -GMaxWidth=512 -GMaxHeight=4095)
set_source_files_properties(test_support.cpp test_support_filter.cpp PROPERTIES COMPILE_OPTIONS "${ELAS_WARNINGS}")
target_compile_definitions(elas_support_tests PRIVATE ELAS_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared")
if(TARGET elas_cv)
  target_link_libraries(elas_support_tests PRIVATE elas_cv)
  target_compile_definitions(elas_support_tests PRIVATE ELAS_HAVE_CV=1)
endif()
# The largest NumDisp SPEC §10 allows (MaxWidth 2048): its own model in the
# test program only.
elas_verilate(elas_support_tests TOP elas_support PREFIX Vsupport256 SOURCES ${ELAS_SUPPORT_RTL}
  ARGS -GNumDisp=256 -GMaxWidth=2048 -GMaxHeight=2047)
# [long] cases (20,000-frame stress) carry the ctest label `long`: `make
# test` leaves them out, `make test-long` runs them.
elas_catch_discover_tests(elas_support_tests TEST_SPEC "~[long]")
elas_catch_discover_tests(elas_support_tests TEST_SPEC "[long]" TEST_PREFIX "long: " PROPERTIES LABELS long)
