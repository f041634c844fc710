# elas-rtl-bench: cycles and simulation speed of the verilated cores. Each
# core's model library is linked when its verif/ subdirectory is built.
add_executable(elas-rtl-bench elas_rtl_bench.cpp)
target_link_libraries(elas-rtl-bench PRIVATE elas_core elas_verif_common)
set_source_files_properties(elas_rtl_bench.cpp PROPERTIES COMPILE_OPTIONS "${ELAS_WARNINGS}")
if(TARGET elas_vsupport)
  target_link_libraries(elas-rtl-bench PRIVATE elas_vsupport)
  target_compile_definitions(elas-rtl-bench PRIVATE ELAS_HAVE_SUPPORT=1)
endif()
if(TARGET elas_vdense)
  target_link_libraries(elas-rtl-bench PRIVATE elas_vdense)
  target_compile_definitions(elas-rtl-bench PRIVATE ELAS_HAVE_DENSE=1)
endif()
