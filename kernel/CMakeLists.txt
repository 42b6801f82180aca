# arcsweep::kernel — number types, certified filters, exact predicates and constructions, .curves I/O.
add_library(arcsweep_kernel
  src/circle.cpp
  src/constructions.cpp
  src/curves_io.cpp
  src/huge_pages.cpp
  src/one_root.cpp
  src/predicates.cpp
  src/rational.cpp
  src/recipe_pool.cpp
  src/root_point.cpp
  src/stats.cpp
  src/tighter.cpp
  src/xcurve.cpp
)
add_library(arcsweep::kernel ALIAS arcsweep_kernel)
target_include_directories(arcsweep_kernel PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                           $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(arcsweep_kernel PUBLIC PkgConfig::ARCSWEEP_GMP PRIVATE $<BUILD_INTERFACE:arcsweep_warnings>)
set_target_properties(arcsweep_kernel PROPERTIES EXPORT_NAME kernel)
