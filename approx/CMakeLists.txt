# arcsweep::approx — SVG input and curve approximation (biarcs, flattening) with a certified
# tolerance (docs/approx.md). Depends on the kernel (records, exact orientation) and pugixml.
find_package(pugixml REQUIRED CONFIG)
if(TARGET pugixml::pugixml)
  set(ARCSWEEP_PUGIXML pugixml::pugixml)
else()
  set(ARCSWEEP_PUGIXML pugixml)
endif()

add_library(arcsweep_approx
  src/biarc.cpp
  src/certifier.cpp
  src/measure.cpp
  src/path.cpp
  src/scene.cpp
  src/svg.cpp
)
add_library(arcsweep::approx ALIAS arcsweep_approx)
target_include_directories(arcsweep_approx PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(arcsweep_approx PUBLIC arcsweep::kernel PRIVATE ${ARCSWEEP_PUGIXML} $<BUILD_INTERFACE:arcsweep_warnings>)
set_target_properties(arcsweep_approx PROPERTIES EXPORT_NAME approx)
