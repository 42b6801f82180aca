# arcsweep::render: the headless GL context (OSMesa / EGL), the five drawing methods, PNG output
# and the reference rasterizer (render.hpp). The only library that includes GL headers.
pkg_check_modules(ARCSWEEP_OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(ARCSWEEP_EGL REQUIRED IMPORTED_TARGET egl)
pkg_check_modules(ARCSWEEP_GLU REQUIRED IMPORTED_TARGET glu)
find_package(PNG REQUIRED)

add_library(arcsweep_render
  src/context.cpp src/context_osmesa.cpp src/context_egl.cpp
  src/image.cpp src/view.cpp src/prepare.cpp src/glu_tess.cpp src/renderer.cpp src/reference.cpp)
add_library(arcsweep::render ALIAS arcsweep_render)
target_include_directories(arcsweep_render PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(arcsweep_render
  PUBLIC arcsweep::kernel arcsweep::arrangement arcsweep::approx
  PRIVATE PkgConfig::ARCSWEEP_OSMESA PkgConfig::ARCSWEEP_EGL PkgConfig::ARCSWEEP_GLU PNG::PNG $<BUILD_INTERFACE:arcsweep_warnings>)
set_target_properties(arcsweep_render PROPERTIES EXPORT_NAME render)
