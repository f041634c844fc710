# Verilator models of the RTL and their Catch2 testbenches.
set(ELAS_RTL_DIR ${CMAKE_SOURCE_DIR}/rtl)
file(GLOB_RECURSE ELAS_RTL_PKGS CONFIGURE_DEPENDS ${ELAS_RTL_DIR}/*_pkg.sv)

# Lint flags shared by every model: -Wall must stay clean (a warning fails
# the configure step) but for the waivers of rtl/lint_waivers.vlt (also
# read by scripts/lint.sh), protocol assertions are compiled in.
set(ELAS_VERILATOR_ARGS -Wall ${ELAS_RTL_DIR}/lint_waivers.vlt --assert -O3 --x-assign unique --x-initial unique)

# elas_rtl_sources(<var> <list.f>): the sources of a top from its source
# list (rtl/<dir>/<top>.f: one path a line relative to the list, `//`
# comments), packages left out (elas_verilate adds them first).
function(elas_rtl_sources var list)
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${list})
  get_filename_component(dir ${list} DIRECTORY)
  file(STRINGS ${list} lines)
  set(srcs)
  foreach(line ${lines})
    string(REGEX REPLACE "//.*$" "" line "${line}")
    string(STRIP "${line}" line)
    if(line STREQUAL "" OR line MATCHES "_pkg\\.sv$")
      continue()
    endif()
    get_filename_component(path ${dir}/${line} ABSOLUTE)
    list(APPEND srcs ${path})
  endforeach()
  set(${var} ${srcs} PARENT_SCOPE)
endfunction()
elas_rtl_sources(ELAS_SUPPORT_RTL ${ELAS_RTL_DIR}/support/elas_support.f)
elas_rtl_sources(ELAS_DENSE_RTL ${ELAS_RTL_DIR}/dense/elas_dense.f)

# elas_verilate(<target> TOP <module> PREFIX <Vname> SOURCES <.sv...> [ARGS <extra>])
# Adds a verilated model of TOP to an existing C++ target.
function(elas_verilate target)
  cmake_parse_arguments(V "" "TOP;PREFIX" "SOURCES;ARGS" ${ARGN})
  verilate(${target}
    SOURCES ${ELAS_RTL_PKGS} ${V_SOURCES}
    TOP_MODULE ${V_TOP}
    PREFIX ${V_PREFIX}
    INCLUDE_DIRS ${ELAS_RTL_DIR}/common
    VERILATOR_ARGS ${ELAS_VERILATOR_ARGS} ${V_ARGS})
  # Verilator's own runtime is not -Wextra clean: include its headers as
  # system headers, and compile its runtime sources (verilated.cpp, ...,
  # which find the headers beside themselves) without our warning flags.
  target_include_directories(${target} SYSTEM PRIVATE ${VERILATOR_ROOT}/include ${VERILATOR_ROOT}/include/vltstd)
  get_target_property(srcs ${target} SOURCES)
  foreach(src ${srcs})
    if(src MATCHES "^${VERILATOR_ROOT}/include/")
      set_source_files_properties(${src} TARGET_DIRECTORY ${target} PROPERTIES COMPILE_OPTIONS "-Wno-unused-parameter")
    endif()
  endforeach()
endfunction()

# Testbench support shared by every bench: AXI-Stream source/sink/monitor,
# AXI4-Lite master, clocking.
add_library(elas_verif_common INTERFACE)
target_include_directories(elas_verif_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_link_libraries(elas_verif_common INTERFACE elas_core)

# ELAS_VERIF_SUBDIRS narrows the verilated models built (a developer's
# private build dir); the default builds all of them.
set(ELAS_VERIF_SUBDIRS "common;support;dense;soc;bench;wrap" CACHE STRING "verif/ subdirectories to build")
foreach(sub ${ELAS_VERIF_SUBDIRS})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()

# The RTL's vendor-primitive branches (what synthesis builds) against the
# behavioural models simulated above: SAT proofs with Yosys's cell models.
# `make test` runs every proof but the 80-bit popcount_array one (the
# support core's census width, ~6.5 min of one core), which is labelled
# `long` (`make test-long`, `make check-primitives`): with it, `make test`
# and the sanitizer subset took 28 of CI's 30 minutes on a fresh clone
# (measured 2026-12-21), without it they fit with room. A missing yosys
# fails under CI=true and skips elsewhere (need-tools.sh).
if(NOT CMAKE_CROSSCOMPILING)
  add_test(NAME rtl.primitives_equiv
           COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/tests/need-tools.sh yosys --
                   bash ${CMAKE_SOURCE_DIR}/scripts/check-primitives-equiv.sh --quick)
  add_test(NAME rtl.primitives_equiv_80bit
           COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/tests/need-tools.sh yosys --
                   bash ${CMAKE_SOURCE_DIR}/scripts/check-primitives-equiv.sh --wide)
  set_tests_properties(rtl.primitives_equiv rtl.primitives_equiv_80bit PROPERTIES SKIP_RETURN_CODE 77)
  # ~6 min of CPU; 25 min (ctest's default timeout) of wall were not enough
  # on this machine at load 18.
  set_tests_properties(rtl.primitives_equiv_80bit PROPERTIES COST 10000 TIMEOUT 5400 LABELS long)
endif()

if(NOT CMAKE_CROSSCOMPILING)
  # The source lists are whole and true (and the check catches a stray file).
  add_test(NAME rtl.source_lists COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/tests/check-rtl-lists.sh)
  add_test(NAME rtl.source_lists_self_test COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/tests/check-rtl-lists.sh --self-test)
  # `make lint`: every top, wrapper and rtl/common block -Wall clean.
  add_test(NAME rtl.lint COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/lint.sh)
  # Bad synthesis parameters stop Verilator and Yosys with their message
  # (needs yosys: a missing one fails, it does not skip).
  add_test(NAME rtl.param_checks COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/tests/check-param-checks.sh)
endif()
