cmake_minimum_required(VERSION 3.20)
project(elas_soc VERSION 0.1.0 LANGUAGES CXX)

# Verilated C++ inherits these flags: default to an optimised build.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(ELAS_BUILD_TOOLS "Build the OpenCV command-line tools" ON)
option(ELAS_BUILD_TESTS "Build the Catch2 tests" ON)
option(ELAS_BUILD_VERIF "Verilate the RTL and build its testbenches" ON)

# Warnings for our own code only (verilated sources get their own flags).
set(ELAS_WARNINGS -Wall -Wextra)

# `make sanitize` (its own build directory): AddressSanitizer and
# UndefinedBehaviorSanitizer on every target, the verilated models
# included; any finding aborts the test (-fno-sanitize-recover).
option(ELAS_SANITIZE "Build with ASan + UBSan (make sanitize)" OFF)
if(ELAS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
endif()

# 64-bit file offsets and inode numbers on 32-bit targets (the Cortex-A9):
# without them readdir() fails with EOVERFLOW on file systems with 64-bit
# directory cookies (seen under qemu-arm on this machine's file system).
if(CMAKE_SIZEOF_VOID_P EQUAL 4)
  add_compile_definitions(_FILE_OFFSET_BITS=64)
endif()

include(CTest)
find_package(Threads REQUIRED)

add_subdirectory(host/core)
add_subdirectory(host/driver)

if(ELAS_BUILD_TESTS)
  find_package(Catch2 2 REQUIRED)
  include(Catch)
  # Every ctest must run a test: a name with ';' is split in two by
  # catch_discover_tests, and each half used to match nothing and pass.
  function(elas_catch_discover_tests target)
    catch_discover_tests(${target} EXTRA_ARGS --warn NoTests ${ARGN})
  endfunction()
  add_library(elas_catch_main STATIC cmake/catch_main.cpp)
  target_link_libraries(elas_catch_main PUBLIC Catch2::Catch2)
endif()

# The OpenCV-free board tool (also what the cross build ships).
add_subdirectory(host/board)

if(ELAS_BUILD_TOOLS)
  find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs calib3d)
  find_package(CLI11 REQUIRED)
  find_package(fmt REQUIRED)
  find_package(nlohmann_json 3 REQUIRED)
  add_subdirectory(host/cli)
  if(NOT ELAS_SANITIZE)  # timing programs, no test runs them
    add_subdirectory(bench)
  endif()
endif()

if(ELAS_BUILD_TESTS)
  add_subdirectory(host/tests)
endif()

# Checks of the Vivado/PetaLinux scripts without the vendor tools.
add_subdirectory(scripts/tests)

if(ELAS_BUILD_VERIF)
  find_package(verilator 5.0 REQUIRED HINTS $ENV{VERILATOR_ROOT})
  add_subdirectory(verif)
endif()
