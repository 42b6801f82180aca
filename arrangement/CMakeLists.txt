# arcsweep::arrangement — see ../docs and DESIGN.md; its sources arrive with the issue that builds this layer.
add_library(arcsweep_arrangement INTERFACE)
add_library(arcsweep::arrangement ALIAS arcsweep_arrangement)
target_include_directories(arcsweep_arrangement INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(arcsweep_arrangement INTERFACE arcsweep::kernel)
