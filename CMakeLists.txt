# arcsweep: exact arrangements of segments and circular arcs, and drawing vector graphics from them.
cmake_minimum_required(VERSION 3.16)
project(arcsweep VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type (Release, Debug, RelWithDebInfo)" FORCE)
endif()

option(ARCSWEEP_BUILD_TESTS    "Build the Catch2 tests"                                 ON)
option(ARCSWEEP_BUILD_TOOLS    "Build the arcsweep command-line tool"                   ON)
option(ARCSWEEP_BUILD_FUZZERS  "Build libFuzzer targets (needs clang)"                 OFF)
option(ARCSWEEP_SANITIZE       "Build everything with AddressSanitizer + UBSan"         OFF)
option(ARCSWEEP_BUILD_BENCH    "Build the benchmarks (bench/)"                          ON)
option(ARCSWEEP_WERROR         "Treat warnings as errors"                               OFF)
option(ARCSWEEP_SWEEP_CHECKS   "Check the sweep's invariants at every event (slow; the ASan and fuzz builds)" OFF)

# Warnings on for our own targets only (not for third-party headers, which are SYSTEM).
add_library(arcsweep_warnings INTERFACE)
target_compile_options(arcsweep_warnings INTERFACE -Wall -Wextra -Wpedantic
                       $<$<BOOL:${ARCSWEEP_WERROR}>:-Werror>)

if(ARCSWEEP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(ARCSWEEP_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "ARCSWEEP_BUILD_FUZZERS needs clang (CXX=clang++)")
  endif()
  # Instrument everything for coverage; only the fuzz executables link libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Every dependency is a Debian package (scripts/test.sh installs them); nothing is fetched.
find_package(PkgConfig REQUIRED)
pkg_check_modules(ARCSWEEP_GMP REQUIRED IMPORTED_TARGET gmpxx gmp)  # prefix: CGAL's own FindGMP reads GMP_*

add_subdirectory(kernel)
add_subdirectory(arrangement)
add_subdirectory(approx)
add_subdirectory(render)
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
add_subdirectory(fuzz)
