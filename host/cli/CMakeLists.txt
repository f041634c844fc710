# OpenCV edge: image I/O, evaluation, synthetic scenes, and the elas-soc tool.
add_library(elas_cv STATIC image_io.cpp evaluate.cpp)
target_include_directories(elas_cv PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(elas_cv PUBLIC elas_core ${OpenCV_LIBS})
target_include_directories(elas_cv SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_compile_options(elas_cv PRIVATE ${ELAS_WARNINGS})

add_executable(elas-soc elas_soc.cpp)
target_link_libraries(elas-soc PRIVATE elas_cv elas_driver CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json)
target_compile_options(elas-soc PRIVATE ${ELAS_WARNINGS})
