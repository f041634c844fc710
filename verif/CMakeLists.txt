# Verilator models of the RTL and their Catch2 testbenches.
set(ELAS_RTL_DIR ${CMAKE_SOURCE_DIR}/rtl)
file(GLOB_RECURSE ELAS_RTL_PKGS CONFIGURE_DEPENDS ${ELAS_RTL_DIR}/*_pkg.sv)

# Lint flags shared by every model: -Wall must stay clean (a warning fails
# the configure step), protocol assertions are compiled in.
set(ELAS_VERILATOR_ARGS -Wall --assert -O3 --x-assign unique --x-initial unique)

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
find_program(ELAS_YOSYS yosys)
if(ELAS_YOSYS)
  add_test(NAME rtl.primitives_equiv
           COMMAND bash ${CMAKE_SOURCE_DIR}/scripts/check-primitives-equiv.sh --quick)
endif()
