# Checks of the hardware flow that run without the vendor tools
# (docs/hardware.md, "What is checked here"): the Vivado Tcl against a stub
# in tclsh, mutations of it, the generated files, the device-tree fragment
# with cpp + dtc, the PetaLinux setup against stub commands, the wrappers'
# parameter and port lists, the generated C++ header. A missing tclsh,
# cpp or dtc fails under CI=true and skips otherwise (need-tools.sh).
set(T ${CMAKE_CURRENT_SOURCE_DIR})
set(W ${CMAKE_CURRENT_BINARY_DIR})
set(NEED ${T}/need-tools.sh)

function(elas_hw_test name)
  cmake_parse_arguments(H "" "" "TOOLS;COMMAND" ${ARGN})
  add_test(NAME hw.${name} COMMAND bash ${NEED} ${H_TOOLS} -- ${H_COMMAND})
  set_tests_properties(hw.${name} PROPERTIES SKIP_RETURN_CODE 77 LABELS hw)
endfunction()

# The whole flow (OOC, block design, implementation, XSA) on the stub.
elas_hw_test(vivado_stub.defaults TOOLS tclsh
  COMMAND tclsh ${T}/run-vivado-stub.tcl -- -out ${W}/vivado_defaults)
elas_hw_test(vivado_stub.two_pairs_board_options TOOLS tclsh
  COMMAND tclsh ${T}/run-vivado-stub.tcl -board-parts "xilinx.com:zc706:part0:1.3 xilinx.com:zc706:part0:1.4"
          -- -out ${W}/vivado_options -pairs 2 -clock_mhz 150 -num_disp 64 -support_window 11
          -dense_window 7 -max_width 1024 -max_height 768 -jobs 4)
elas_hw_test(vivado_stub.one_pair_window13 TOOLS tclsh
  COMMAND tclsh ${T}/run-vivado-stub.tcl -- -out ${W}/vivado_w13 -flow impl -support_window 13
          -dense_window 3 -num_disp 256 -board none)
# The dual build at D = 128: -dense_lut_lanes auto resolves to 96 lanes
# (3/4 of D), which fits 900 DSP48E1 (docs/hardware-resources.md).
elas_hw_test(vivado_stub.two_pairs_d128_lut_lanes TOOLS tclsh
  COMMAND tclsh ${T}/run-vivado-stub.tcl -- -out ${W}/vivado_dual -pairs 2 -flow ooc)
elas_hw_test(vivado_stub.dual_lut_lanes_auto TOOLS tclsh
  COMMAND tclsh ${T}/check-lut-lanes.tcl)
elas_hw_test(vivado_mutations TOOLS tclsh COMMAND tclsh ${T}/mutations.tcl ${W}/mutations)

# The committed defaults are what scripts/hw/elas_hw.tcl generates.
elas_hw_test(generated_current TOOLS tclsh COMMAND tclsh ${CMAKE_SOURCE_DIR}/scripts/hw/gen-hw.tcl --committed --check)

# The device-tree fragment: dtc against a Zynq skeleton, compared with the map.
elas_hw_test(dtsi.one_pair TOOLS tclsh cpp dtc COMMAND tclsh ${T}/check-dtsi.tcl ${W}/dtsi1)
elas_hw_test(dtsi.two_pairs_options TOOLS tclsh cpp dtc
  COMMAND tclsh ${T}/check-dtsi.tcl ${W}/dtsi2 -pairs 2 -max_width 1024 -max_height 600 -num_disp 192 -support_window 13)
foreach(c irq reg size syntax)
  elas_hw_test(dtsi.catches_${c} TOOLS tclsh cpp dtc COMMAND tclsh ${T}/check-dtsi.tcl ${W}/dtsi_${c} -corrupt ${c})
endforeach()

elas_hw_test(petalinux_setup TOOLS tclsh COMMAND bash ${T}/check-petalinux-setup.sh ${W}/petalinux)

foreach(core support dense)
  elas_hw_test(wrap_ports.${core} TOOLS tclsh
    COMMAND tclsh ${T}/check-wrap-ports.tcl ${CMAKE_SOURCE_DIR}/rtl/${core}/elas_${core}.sv
            ${CMAKE_SOURCE_DIR}/rtl/wrap/elas_${core}_wrap.v)
endforeach()

# The generated C++ header: compiles -Wall -Wextra clean and equals the JSON.
add_library(elas_hw_map INTERFACE)
target_include_directories(elas_hw_map INTERFACE ${CMAKE_SOURCE_DIR}/scripts/hw)
if(TARGET nlohmann_json::nlohmann_json AND ELAS_BUILD_TESTS)
  add_executable(elas_hw_map_tests test_hw_map.cpp)
  target_link_libraries(elas_hw_map_tests PRIVATE elas_hw_map nlohmann_json::nlohmann_json elas_catch_main)
  target_compile_options(elas_hw_map_tests PRIVATE ${ELAS_WARNINGS})
  target_compile_definitions(elas_hw_map_tests PRIVATE ELAS_HW_MAP_JSON="${CMAKE_SOURCE_DIR}/scripts/hw/address_map.json")
  elas_catch_discover_tests(elas_hw_map_tests TEST_PREFIX "hw.header: " PROPERTIES LABELS hw)
endif()

elas_hw_test(make_vivado_without_vivado TOOLS make COMMAND bash ${T}/check-make-vivado.sh ${CMAKE_SOURCE_DIR})
elas_hw_test(resource_table_render TOOLS tclsh COMMAND bash ${T}/check-resource-table.sh ${W}/resource_table)
