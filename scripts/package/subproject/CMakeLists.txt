# A parent project that vendors arcsweep's source tree (add_subdirectory), as a CAD or GIS project
# might: the README's example linked to arcsweep::arcsweep. scripts/package/check.sh then checks that
# the subproject added no tests and left the parent's build type alone.
cmake_minimum_required(VERSION 3.16)
project(arcsweep_parent LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(PARENT_BUILD_TYPE "${CMAKE_BUILD_TYPE}")
enable_testing()

add_subdirectory(${ARCSWEEP_SOURCE} arcsweep)
add_executable(example_subproject ${EXAMPLE_SOURCE})
target_link_libraries(example_subproject PRIVATE arcsweep::arcsweep)

if(NOT "${CMAKE_BUILD_TYPE}" STREQUAL "${PARENT_BUILD_TYPE}")
  message(FATAL_ERROR "arcsweep changed the parent's CMAKE_BUILD_TYPE to '${CMAKE_BUILD_TYPE}'")
endif()
foreach(target arcsweep_tests arcsweep arcsweep_cgal_oracle bench_arrangement arcsweep_render)
  if(TARGET ${target})
    message(FATAL_ERROR "arcsweep as a subproject defined the target ${target}")
  endif()
endforeach()
