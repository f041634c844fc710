# elas-board: the pipeline on the ZC706 under PetaLinux (UIO + u-dma-buf),
# OpenCV-free (libpng, CLI11, nlohmann-json), so it cross-compiles with the
# core and the driver. Built here too, for its tests and `--backend sim`.
find_package(PNG REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# The pipeline options elas-soc match and elas-board share.
add_library(elas_cli_options STATIC ${CMAKE_SOURCE_DIR}/host/cli/pipeline_options.cpp)
target_include_directories(elas_cli_options PUBLIC ${CMAKE_SOURCE_DIR}/host/cli)
target_link_libraries(elas_cli_options PUBLIC elas_core CLI11::CLI11)
target_compile_options(elas_cli_options PRIVATE ${ELAS_WARNINGS})

add_library(elas_board_io STATIC board_io.cpp)
target_include_directories(elas_board_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(elas_board_io PUBLIC elas_core PNG::PNG)
target_compile_options(elas_board_io PRIVATE ${ELAS_WARNINGS})

add_executable(elas-board elas_board.cpp)
target_link_libraries(elas-board PRIVATE elas_board_io elas_cli_options elas_driver nlohmann_json::nlohmann_json)
target_compile_options(elas-board PRIVATE ${ELAS_WARNINGS})

if(ELAS_BUILD_TESTS)
  add_executable(elas_board_tests test_board_io.cpp)
  target_link_libraries(elas_board_tests PRIVATE elas_board_io elas_catch_main)
  target_compile_options(elas_board_tests PRIVATE ${ELAS_WARNINGS})
  elas_catch_discover_tests(elas_board_tests)
  # The tool end to end (under the cross emulator when cross-compiled).
  add_test(NAME cli.elas_board
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_board_cli.sh $<TARGET_FILE:elas-board>
                   "${CMAKE_CROSSCOMPILING_EMULATOR}" "$<$<TARGET_EXISTS:elas-soc>:$<TARGET_FILE:elas-soc>>")
endif()
