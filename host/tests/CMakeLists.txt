# A fake sysfs/dev tree for the UIO platform's tests (here and the
# fake-UIO frame in verif/soc).
add_library(elas_fake_uio STATIC support/fake_uio_tree.cpp)
target_include_directories(elas_fake_uio PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(elas_fake_uio PUBLIC elas_core)
target_compile_options(elas_fake_uio PRIVATE ${ELAS_WARNINGS})

# Tests of the host core library (reference model, geometry, driver).
file(GLOB ELAS_HOST_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(elas_host_tests ${ELAS_HOST_TESTS})
target_link_libraries(elas_host_tests PRIVATE elas_core elas_driver elas_fake_uio elas_catch_main)
target_compile_options(elas_host_tests PRIVATE ${ELAS_WARNINGS})
target_compile_definitions(elas_host_tests PRIVATE ELAS_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared")
elas_catch_discover_tests(elas_host_tests)

if(TARGET elas-soc)
  add_test(NAME cli.elas_soc COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_cli.sh $<TARGET_FILE:elas-soc>)
endif()
if(TARGET elas-soc)
  add_test(NAME accuracy.spec12_dev_pairs
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_spec12.sh $<TARGET_FILE:elas-soc> ${CMAKE_SOURCE_DIR}/../shared/datasets)
  set_tests_properties(accuracy.spec12_dev_pairs PROPERTIES SKIP_RETURN_CODE 77)
  # SPEC v2.1: --no-support-lr --min-support 20 --grid 20 is v2 bit for bit
  add_test(NAME cli.v2_compat
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_v2_compat.sh $<TARGET_FILE:elas-soc> ${CMAKE_SOURCE_DIR}/../shared/datasets)
  set_tests_properties(cli.v2_compat PROPERTIES SKIP_RETURN_CODE 77)
endif()

# Tests of the OpenCV edge (evaluation, image I/O).
if(TARGET elas_cv)
  add_executable(elas_cv_tests cv/test_evaluate.cpp cv/test_postprocess.cpp cv/test_board_gray.cpp)
  target_link_libraries(elas_cv_tests PRIVATE elas_cv elas_board_io elas_catch_main)
  target_compile_definitions(elas_cv_tests PRIVATE ELAS_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared")
  target_compile_options(elas_cv_tests PRIVATE ${ELAS_WARNINGS})
  elas_catch_discover_tests(elas_cv_tests)
endif()
