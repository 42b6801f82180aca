# A separate project using an installed arcsweep, as a CAD or GIS project would: the README's
# example (extracted by scripts/package/check.sh into example.cpp), built once through
# find_package and once through pkg-config.
cmake_minimum_required(VERSION 3.16)
project(arcsweep_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(arcsweep 0.1 CONFIG REQUIRED)
add_executable(example_cmake ${EXAMPLE_SOURCE})
target_link_libraries(example_cmake PRIVATE arcsweep::arcsweep)

find_package(PkgConfig REQUIRED)
pkg_check_modules(ARCSWEEP_PC REQUIRED IMPORTED_TARGET arcsweep)
add_executable(example_pkgconfig ${EXAMPLE_SOURCE})
target_link_libraries(example_pkgconfig PRIVATE PkgConfig::ARCSWEEP_PC)
