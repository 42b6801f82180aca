# Benchmarks: side by side with the peer (CGAL, GLU) in the same run, reported as ratios.
add_executable(bench_arrangement bench_arrangement.cpp)
target_include_directories(bench_arrangement PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(bench_arrangement PRIVATE arcsweep::arrangement arcsweep_cgal_oracle arcsweep_warnings)

# Approximation throughput (cubics/s) on the bundled SVGs; Google Benchmark from Debian.
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(bench_approx bench_approx.cpp)
  target_compile_definitions(bench_approx PRIVATE ARCSWEEP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(bench_approx PRIVATE arcsweep::approx benchmark::benchmark arcsweep_warnings)
endif()

# The decomposition pipeline on the bundled SVGs, and our triangles against the GLU tessellator.
pkg_check_modules(ARCSWEEP_GLU IMPORTED_TARGET glu)
if(ARCSWEEP_GLU_FOUND)
  add_executable(bench_decompose bench_decompose.cpp)
  target_compile_definitions(bench_decompose PRIVATE ARCSWEEP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(bench_decompose PRIVATE arcsweep::arrangement arcsweep::approx PkgConfig::ARCSWEEP_GLU arcsweep_warnings)
else()
  message(STATUS "GLU (libglu1-mesa-dev) not found: bench_decompose is not built")
endif()

# Booleans on a real map against GEOS, Clipper 6 (Debian libgeos-dev, libpolyclipping-dev) and
# CGAL's Polygon_set_2, which bench_boolean.cpp includes itself (the oracle library's boolean
# operations are over circle-segment curves only).
pkg_check_modules(ARCSWEEP_GEOS IMPORTED_TARGET geos)
pkg_check_modules(ARCSWEEP_CLIPPER IMPORTED_TARGET polyclipping)
if(ARCSWEEP_GEOS_FOUND AND ARCSWEEP_CLIPPER_FOUND)
  find_package(CGAL REQUIRED)
  add_executable(bench_boolean bench_boolean.cpp)
  target_compile_definitions(bench_boolean PRIVATE ARCSWEEP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_include_directories(bench_boolean PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(bench_boolean PRIVATE arcsweep::arrangement arcsweep_cgal_oracle CGAL::CGAL PkgConfig::ARCSWEEP_GEOS PkgConfig::ARCSWEEP_CLIPPER arcsweep_warnings)
else()
  message(STATUS "GEOS or Clipper 6 (libgeos-dev, libpolyclipping-dev) not found: bench_boolean is not built")
endif()
