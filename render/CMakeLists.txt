# arcsweep::render — see ../docs and DESIGN.md; its sources arrive with the issue that builds this layer.
add_library(arcsweep_render INTERFACE)
add_library(arcsweep::render ALIAS arcsweep_render)
target_include_directories(arcsweep_render INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(arcsweep_render INTERFACE arcsweep::kernel)
