# The simulated SoC: AXI DMA and memory models around the verilated cores,
# behind the driver's Platform interface. elas-soc links it for
# `--backend sim`. The cores are the D = 128 models of elas_vsupport /
# elas_vdense; a build without those (the cross build, ELAS_VERIF_SUBDIRS
# "soc") verilates a small synthesis of its own for the fake-UIO frame:
# D = 64, MaxWidth 128, MaxHeight 127. The frame tests, the tools'
# `--backend sim` and its CLI test need the synthesis defaults, so they are
# built with the D = 128 models only (with the small ones every frame test
# and the CLI checks would fail on the sizes, not on the code).
set(ELAS_SIMSOC_SOURCES memory_model.cpp axi_dma_model.cpp sim_platform.cpp)
set(ELAS_SIMSOC_DEFAULTS OFF)
if(TARGET elas_vsupport AND TARGET elas_vdense)
  set(ELAS_SIMSOC_DEFAULTS ON)
endif()
if(ELAS_SIMSOC_DEFAULTS)
  add_library(elas_simsoc STATIC ${ELAS_SIMSOC_SOURCES})
  target_link_libraries(elas_simsoc PUBLIC elas_driver elas_vsupport elas_vdense elas_verif_common)
else()
  add_library(elas_simsoc STATIC ${ELAS_SIMSOC_SOURCES})
  target_link_libraries(elas_simsoc PUBLIC elas_driver elas_verif_common Threads::Threads)
  target_include_directories(elas_simsoc SYSTEM PUBLIC ${VERILATOR_ROOT}/include ${VERILATOR_ROOT}/include/vltstd)
  elas_verilate(elas_simsoc TOP elas_support PREFIX Vsupport_small SOURCES ${ELAS_SUPPORT_RTL}
    ARGS -GNumDisp=64 -GMaxWidth=128 -GMaxHeight=127)
  elas_verilate(elas_simsoc TOP elas_dense PREFIX Vdense_small SOURCES ${ELAS_DENSE_RTL}
    ARGS -GNumDisp=64 -GMaxWidth=128 -GMaxHeight=127)
  target_compile_definitions(elas_simsoc PRIVATE ELAS_SOC_SUPPORT_MODEL=Vsupport_small ELAS_SOC_DENSE_MODEL=Vdense_small)
endif()
target_include_directories(elas_simsoc PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
set_source_files_properties(${ELAS_SIMSOC_SOURCES} PROPERTIES COMPILE_OPTIONS "${ELAS_WARNINGS}")

# The frame tests read the development pairs through the OpenCV edge.
if(TARGET elas_cv AND ELAS_SIMSOC_DEFAULTS)
  add_executable(elas_soc_tests test_axi_dma_model.cpp test_sim_soc.cpp test_pipeline.cpp)
  target_link_libraries(elas_soc_tests PRIVATE elas_simsoc elas_cv elas_catch_main)
  set_source_files_properties(test_axi_dma_model.cpp test_sim_soc.cpp test_pipeline.cpp PROPERTIES COMPILE_OPTIONS "${ELAS_WARNINGS}")
  target_compile_definitions(elas_soc_tests PRIVATE ELAS_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared")
  # [long] cases (cones, 5,000 stress frames) carry the ctest label `long`:
  # `make test` leaves them out, `make test-long` runs them.
  elas_catch_discover_tests(elas_soc_tests TEST_SPEC "~[long]")
  elas_catch_discover_tests(elas_soc_tests TEST_SPEC "[long]" TEST_PREFIX "long: " PROPERTIES LABELS long)
endif()

# Whole frames through UioPlatform over a fake sysfs/dev tree, the SoC
# behind the mappings (native and under qemu-arm in `make cross`).
if(TARGET elas_fake_uio)
  add_library(elas_uio_emulator STATIC uio_emulator.cpp)
  target_link_libraries(elas_uio_emulator PUBLIC elas_simsoc elas_fake_uio)
  target_compile_options(elas_uio_emulator PRIVATE ${ELAS_WARNINGS})
  add_executable(elas_uio_frame_tests test_uio_frame.cpp)
  target_link_libraries(elas_uio_frame_tests PRIVATE elas_uio_emulator elas_catch_main)
  target_compile_options(elas_uio_frame_tests PRIVATE ${ELAS_WARNINGS})
  elas_catch_discover_tests(elas_uio_frame_tests)
endif()

if(TARGET elas-soc AND ELAS_SIMSOC_DEFAULTS)
  target_link_libraries(elas-soc PRIVATE elas_simsoc)
  target_compile_definitions(elas-soc PRIVATE ELAS_HAVE_SIM=1)
endif()
# elas-board's `--backend sim` with the synthesis-default cores (not the
# cross build's small ones: the board has the real hardware).
if(TARGET elas-board AND ELAS_SIMSOC_DEFAULTS)
  target_link_libraries(elas-board PRIVATE elas_simsoc)
  target_compile_definitions(elas-board PRIVATE ELAS_HAVE_SIM=1)
endif()

if(TARGET elas-soc AND ELAS_SIMSOC_DEFAULTS)
  add_test(NAME cli.backend_sim
           COMMAND bash ${CMAKE_SOURCE_DIR}/host/tests/cli/test_sim_backend.sh $<TARGET_FILE:elas-soc>
                   ${CMAKE_SOURCE_DIR}/../shared/datasets)
  set_tests_properties(cli.backend_sim PROPERTIES SKIP_RETURN_CODE 77)
endif()
