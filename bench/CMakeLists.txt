# Benchmarks: each bench/<name>.cpp becomes build/bin/<name with - for _>.
file(GLOB ELAS_BENCHES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${ELAS_BENCHES})
  get_filename_component(stem ${src} NAME_WE)
  string(REPLACE "_" "-" exe ${stem})
  add_executable(${exe} ${src})
  target_link_libraries(${exe} PRIVATE elas_core elas_cv CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json)
  target_compile_options(${exe} PRIVATE ${ELAS_WARNINGS})
endforeach()

# CGAL only as a yardstick in elas-bench-delaunay --cgal, never in the
# product; optional (Debian's libcgal-dev), the bench says when it is absent.
find_package(CGAL QUIET)
if(CGAL_FOUND)
  target_link_libraries(elas-bench-delaunay PRIVATE CGAL::CGAL)
  target_compile_definitions(elas-bench-delaunay PRIVATE ELAS_BENCH_CGAL=1)
  message(STATUS "elas-bench-delaunay: CGAL ${CGAL_VERSION} for the --cgal comparison")
else()
  message(STATUS "elas-bench-delaunay: CGAL not found, --cgal unavailable (apt-get install libcgal-dev)")
endif()
