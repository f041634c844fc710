# Benchmarks: each bench/<name>.cpp becomes build/bin/<name with - for _>.
file(GLOB ELAS_BENCHES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${ELAS_BENCHES})
  get_filename_component(stem ${src} NAME_WE)
  string(REPLACE "_" "-" exe ${stem})
  add_executable(${exe} ${src})
  target_link_libraries(${exe} PRIVATE elas_core elas_cv CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json)
  target_compile_options(${exe} PRIVATE ${ELAS_WARNINGS})
endforeach()
