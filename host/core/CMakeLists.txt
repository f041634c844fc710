# The core library: algorithms, reference model, driver. No OpenCV, so that
# it cross-compiles for the Zynq's Cortex-A9.
file(GLOB ELAS_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)

# The register map is written once, in the RTL package; the driver's header
# is generated from it.
set(ELAS_REGMAP_PKG ${CMAKE_SOURCE_DIR}/rtl/common/elas_regmap_pkg.sv)
set(ELAS_GEN_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated)
set(ELAS_REGMAP_HPP ${ELAS_GEN_DIR}/elas/regmap_generated.hpp)
add_custom_command(OUTPUT ${ELAS_REGMAP_HPP}
  COMMAND ${CMAKE_COMMAND} -DIN=${ELAS_REGMAP_PKG} -DOUT=${ELAS_REGMAP_HPP} -P ${CMAKE_SOURCE_DIR}/cmake/gen_regmap.cmake
  DEPENDS ${ELAS_REGMAP_PKG} ${CMAKE_SOURCE_DIR}/cmake/gen_regmap.cmake
  COMMENT "Generating regmap_generated.hpp from elas_regmap_pkg.sv")
add_custom_target(elas_regmap DEPENDS ${ELAS_REGMAP_HPP})

add_library(elas_core STATIC ${ELAS_CORE_SOURCES} ${ELAS_REGMAP_HPP})
target_include_directories(elas_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${ELAS_GEN_DIR})
target_compile_options(elas_core PRIVATE ${ELAS_WARNINGS})
target_link_libraries(elas_core PUBLIC Threads::Threads)

# Hamming costs are popcounts: without -mpopcnt, x86-64 GCC calls a software
# routine for __builtin_popcountll (every x86-64-v2 CPU has the instruction).
include(CheckCXXCompilerFlag)
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  check_cxx_compiler_flag(-mpopcnt ELAS_HAVE_MPOPCNT)
  if(ELAS_HAVE_MPOPCNT)
    target_compile_options(elas_core PUBLIC -mpopcnt)
  endif()
endif()
