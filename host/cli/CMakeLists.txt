# OpenCV edge: image I/O, evaluation, synthetic scenes, and the elas-soc tool.
add_library(elas_cv STATIC image_io.cpp evaluate.cpp postprocess.cpp eval_set.cpp)
target_include_directories(elas_cv PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(elas_cv PUBLIC elas_core ${OpenCV_LIBS} fmt::fmt)
target_include_directories(elas_cv SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_compile_options(elas_cv PRIVATE ${ELAS_WARNINGS})

add_executable(elas-soc elas_soc.cpp)
# elas_driver: the hardware report types and the ZC706 frame-rate model
# (the sim backend itself comes with verif/soc); elas_cli_options: the
# pipeline options elas-board shares.
target_link_libraries(elas-soc PRIVATE elas_cv elas_cli_options elas_driver CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json)
target_compile_options(elas-soc PRIVATE ${ELAS_WARNINGS})
