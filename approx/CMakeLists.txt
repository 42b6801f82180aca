# arcsweep::approx — see ../docs and DESIGN.md; its sources arrive with the issue that builds this layer.
add_library(arcsweep_approx INTERFACE)
add_library(arcsweep::approx ALIAS arcsweep_approx)
target_include_directories(arcsweep_approx INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(arcsweep_approx INTERFACE arcsweep::kernel)
