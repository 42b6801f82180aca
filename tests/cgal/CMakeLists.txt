# CGAL, the oracle of the differential tests and the benchmarks' peer, compiled in one small library
# so that its heavy headers are parsed by one translation unit only. Never linked into the library.
find_package(CGAL REQUIRED)
add_library(arcsweep_cgal_oracle STATIC cgal_oracle.cpp)
target_include_directories(arcsweep_cgal_oracle PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# MPFR: the oracle's coordinates where CGAL's to_double cancels (cgal_oracle.cpp, coordinate()).
target_link_libraries(arcsweep_cgal_oracle PUBLIC arcsweep::kernel PRIVATE CGAL::CGAL PkgConfig::ARCSWEEP_MPFR)
