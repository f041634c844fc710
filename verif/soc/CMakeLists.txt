# The simulated SoC: AXI DMA and memory models around the verilated cores
# (the D = 128 models of elas_vsupport / elas_vdense), behind the driver's
# Platform interface. elas-soc links it for `--backend sim`.
if(NOT TARGET elas_vsupport OR NOT TARGET elas_vdense)
  message(FATAL_ERROR "verif/soc needs the support and dense models (ELAS_VERIF_SUBDIRS)")
endif()
add_library(elas_simsoc STATIC memory_model.cpp axi_dma_model.cpp sim_platform.cpp)
target_include_directories(elas_simsoc PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(elas_simsoc PUBLIC elas_driver elas_vsupport elas_vdense elas_verif_common)
set_source_files_properties(memory_model.cpp axi_dma_model.cpp sim_platform.cpp PROPERTIES COMPILE_OPTIONS "${ELAS_WARNINGS}")

# The frame tests read the development pairs through the OpenCV edge.
add_executable(elas_soc_tests test_axi_dma_model.cpp test_sim_soc.cpp)
target_link_libraries(elas_soc_tests PRIVATE elas_simsoc elas_cv elas_catch_main)
set_source_files_properties(test_axi_dma_model.cpp test_sim_soc.cpp PROPERTIES COMPILE_OPTIONS "${ELAS_WARNINGS}")
target_compile_definitions(elas_soc_tests PRIVATE ELAS_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared")
# [long] cases (cones, 5,000 stress frames) carry the ctest label `long`:
# `make test` leaves them out, `make test-long` runs them.
catch_discover_tests(elas_soc_tests TEST_SPEC "~[long]")
catch_discover_tests(elas_soc_tests TEST_SPEC "[long]" TEST_PREFIX "long: " PROPERTIES LABELS long)

if(TARGET elas-soc)
  target_link_libraries(elas-soc PRIVATE elas_simsoc)
  target_compile_definitions(elas-soc PRIVATE ELAS_HAVE_SIM=1)
endif()

if(TARGET elas-soc)
  add_test(NAME cli.backend_sim
           COMMAND bash ${CMAKE_SOURCE_DIR}/host/tests/cli/test_sim_backend.sh $<TARGET_FILE:elas-soc>
                   ${CMAKE_SOURCE_DIR}/../shared/datasets)
  set_tests_properties(cli.backend_sim PROPERTIES SKIP_RETURN_CODE 77)
endif()
