# arcsweep::arrangement — the exact sweep, the DCEL, faces, winding numbers, fill regions.
add_library(arcsweep_arrangement
  src/arrangement.cpp
  src/boolean.cpp
  src/certified_area.cpp
  src/decompose.cpp
  src/region.cpp
  src/snap.cpp
  src/svg.cpp
  src/sweep.cpp
)
add_library(arcsweep::arrangement ALIAS arcsweep_arrangement)
target_include_directories(arcsweep_arrangement PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(arcsweep_arrangement PUBLIC arcsweep::kernel PRIVATE PkgConfig::ARCSWEEP_MPFR $<BUILD_INTERFACE:arcsweep_warnings>)
set_target_properties(arcsweep_arrangement PROPERTIES EXPORT_NAME arrangement)
if(ARCSWEEP_SWEEP_CHECKS)
  # At every event: the status line is in order, and no unmarked neighbour of the block passes
  # through the event (sweep.cpp, ARCSWEEP_SWEEP_DEBUG); a violation aborts with the event point.
  target_compile_definitions(arcsweep_arrangement PRIVATE ARCSWEEP_SWEEP_DEBUG)
endif()
# The sweep's own interface (src/sweep.hpp: pieces, the visitor), not installed: for the tests and
# fuzz targets that drive the sweep directly.
add_library(arcsweep_arrangement_internal INTERFACE)
target_include_directories(arcsweep_arrangement_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(arcsweep_arrangement_internal INTERFACE arcsweep_arrangement)
