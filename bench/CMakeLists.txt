# Benchmarks: side by side with the peer (CGAL, GLU) in the same run, reported as ratios.
add_executable(bench_arrangement bench_arrangement.cpp)
target_include_directories(bench_arrangement PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(bench_arrangement PRIVATE arcsweep::arrangement arcsweep_cgal_oracle arcsweep_warnings)
