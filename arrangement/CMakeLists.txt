# arcsweep::arrangement — the exact sweep, the DCEL, faces, winding numbers, fill regions.
add_library(arcsweep_arrangement
  src/arrangement.cpp
  src/decompose.cpp
  src/svg.cpp
  src/sweep.cpp
)
add_library(arcsweep::arrangement ALIAS arcsweep_arrangement)
target_include_directories(arcsweep_arrangement PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(arcsweep_arrangement PUBLIC arcsweep::kernel PRIVATE arcsweep_warnings)
