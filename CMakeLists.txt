# arcsweep: exact arrangements of segments and circular arcs, and drawing vector graphics from them.
cmake_minimum_required(VERSION 3.16)
project(arcsweep VERSION 0.1.0 LANGUAGES CXX)

# Built on its own, everything is on; as a subproject (add_subdirectory) only the libraries are
# built, and nothing of the parent (build type, tests) is touched.
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(ARCSWEEP_MAIN_PROJECT ON)
else()
  set(ARCSWEEP_MAIN_PROJECT OFF)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(ARCSWEEP_MAIN_PROJECT)
  set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
  if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type (Release, Debug, RelWithDebInfo)" FORCE)
  endif()
endif()

option(ARCSWEEP_BUILD_TESTS    "Build the Catch2 tests"                                 ${ARCSWEEP_MAIN_PROJECT})
option(ARCSWEEP_BUILD_TOOLS    "Build the arcsweep command-line tool"                   ${ARCSWEEP_MAIN_PROJECT})
option(ARCSWEEP_BUILD_RENDER   "Build the render library (OpenGL: OSMesa, EGL, GLU, libpng)" ${ARCSWEEP_MAIN_PROJECT})
option(ARCSWEEP_BUILD_FUZZERS  "Build libFuzzer targets (needs clang)"                 OFF)
option(ARCSWEEP_SANITIZE       "Build everything with AddressSanitizer + UBSan"         OFF)
option(ARCSWEEP_TSAN           "Build everything with ThreadSanitizer"                  OFF)
option(ARCSWEEP_BUILD_BENCH    "Build the benchmarks (bench/)"                          ${ARCSWEEP_MAIN_PROJECT})
option(ARCSWEEP_WERROR         "Treat warnings as errors"                               OFF)
option(ARCSWEEP_SWEEP_CHECKS   "Check the sweep's invariants at every event (slow; the ASan and fuzz builds)" OFF)
option(ARCSWEEP_INSTALL        "Install rules: headers, libraries, CMake package, pkg-config files" ${ARCSWEEP_MAIN_PROJECT})
if(ARCSWEEP_BUILD_TOOLS OR ARCSWEEP_BUILD_TESTS OR ARCSWEEP_BUILD_FUZZERS)
  set(ARCSWEEP_BUILD_RENDER ON)  # the tool, the tests and the fuzz targets draw
endif()

# Warnings on for our own targets only (not for third-party headers, which are SYSTEM).
add_library(arcsweep_warnings INTERFACE)
target_compile_options(arcsweep_warnings INTERFACE -Wall -Wextra -Wpedantic
                       $<$<BOOL:${ARCSWEEP_WERROR}>:-Werror>)

if(ARCSWEEP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(ARCSWEEP_TSAN)
  if(ARCSWEEP_SANITIZE)
    message(FATAL_ERROR "ARCSWEEP_TSAN and ARCSWEEP_SANITIZE exclude each other")
  endif()
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()
if(ARCSWEEP_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "ARCSWEEP_BUILD_FUZZERS needs clang (CXX=clang++)")
  endif()
  # Instrument everything for coverage; only the fuzz executables link libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)
# Every dependency is a Debian package (scripts/test.sh installs them); nothing is fetched.
find_package(PkgConfig REQUIRED)
pkg_check_modules(ARCSWEEP_GMP REQUIRED IMPORTED_TARGET gmpxx gmp)  # prefix: CGAL's own FindGMP reads GMP_*
# MPFR: areas rounded from their exact values (arrangement/src/certified_area.cpp).
pkg_check_modules(ARCSWEEP_MPFR REQUIRED IMPORTED_TARGET mpfr)

# <arcsweep/version.hpp>
configure_file(${PROJECT_SOURCE_DIR}/kernel/version.hpp.in ${PROJECT_BINARY_DIR}/include/arcsweep/version.hpp @ONLY)

add_subdirectory(kernel)
add_subdirectory(arrangement)
add_subdirectory(approx)
if(ARCSWEEP_BUILD_RENDER)
  add_subdirectory(render)
endif()

if(BUILD_SHARED_LIBS)
  foreach(lib arcsweep_kernel arcsweep_arrangement arcsweep_approx arcsweep_render)
    if(TARGET ${lib})
      target_link_options(${lib} PRIVATE -Wl,--version-script=${PROJECT_SOURCE_DIR}/scripts/package/arcsweep.map)
      set_target_properties(${lib} PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
    endif()
  endforeach()
endif()

# arcsweep::arcsweep: the core libraries together (kernel, arrangement, approx), as the installed
# package names them too. (The tool is the executable `arcsweep`, hence the other target name.)
add_library(arcsweep_all INTERFACE)
add_library(arcsweep::arcsweep ALIAS arcsweep_all)
target_link_libraries(arcsweep_all INTERFACE arcsweep::kernel arcsweep::arrangement arcsweep::approx)
set_target_properties(arcsweep_all PROPERTIES EXPORT_NAME arcsweep)

if(ARCSWEEP_BUILD_TOOLS)
  add_subdirectory(tools)
endif()
if(ARCSWEEP_BUILD_TESTS OR ARCSWEEP_BUILD_BENCH)
  add_subdirectory(tests/cgal)  # the CGAL oracle / peer
endif()
if(ARCSWEEP_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(ARCSWEEP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ARCSWEEP_BUILD_TESTS OR ARCSWEEP_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

# ---- install: headers, libraries, the CMake package (find_package(arcsweep)), pkg-config -------
if(ARCSWEEP_INSTALL)
  include(CMakePackageConfigHelpers)
  set(ARCSWEEP_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/arcsweep)
  set(ARCSWEEP_INSTALL_TARGETS arcsweep_kernel arcsweep_arrangement arcsweep_approx arcsweep_all)
  foreach(layer kernel arrangement approx)
    install(DIRECTORY ${PROJECT_SOURCE_DIR}/${layer}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  endforeach()
  if(TARGET arcsweep_render)
    list(APPEND ARCSWEEP_INSTALL_TARGETS arcsweep_render)
    install(DIRECTORY ${PROJECT_SOURCE_DIR}/render/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
    set(ARCSWEEP_HAS_RENDER ON)
  else()
    set(ARCSWEEP_HAS_RENDER OFF)
  endif()
  install(FILES ${PROJECT_BINARY_DIR}/include/arcsweep/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/arcsweep)
  install(TARGETS ${ARCSWEEP_INSTALL_TARGETS} EXPORT arcsweepTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(EXPORT arcsweepTargets NAMESPACE arcsweep:: DESTINATION ${ARCSWEEP_CMAKE_DIR})
  configure_package_config_file(${PROJECT_SOURCE_DIR}/scripts/package/arcsweepConfig.cmake.in
                                ${PROJECT_BINARY_DIR}/arcsweepConfig.cmake INSTALL_DESTINATION ${ARCSWEEP_CMAKE_DIR})
  # 0.x: a minor version may change the API, so only the same minor version is compatible.
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/arcsweepConfigVersion.cmake COMPATIBILITY SameMinorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/arcsweepConfig.cmake ${PROJECT_BINARY_DIR}/arcsweepConfigVersion.cmake
          DESTINATION ${ARCSWEEP_CMAKE_DIR})
  # The .pc files find their prefix from where they lie, so the package can be moved.
  file(RELATIVE_PATH ARCSWEEP_PC_TO_PREFIX "/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/")
  configure_file(${PROJECT_SOURCE_DIR}/scripts/package/arcsweep.pc.in ${PROJECT_BINARY_DIR}/arcsweep.pc @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/arcsweep.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
  if(ARCSWEEP_HAS_RENDER)
    configure_file(${PROJECT_SOURCE_DIR}/scripts/package/arcsweep-render.pc.in ${PROJECT_BINARY_DIR}/arcsweep-render.pc @ONLY)
    install(FILES ${PROJECT_BINARY_DIR}/arcsweep-render.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
  endif()
endif()
