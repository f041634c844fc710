# The driver: OpenCV-free, so that it cross-compiles for the Zynq's
# Cortex-A9 with the core library.
add_library(elas_driver STATIC src/axi_dma.cpp src/elas_driver.cpp src/frame_rate_model.cpp)
target_include_directories(elas_driver PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(elas_driver PUBLIC elas_core)
target_compile_options(elas_driver PRIVATE ${ELAS_WARNINGS})
