# libFuzzer targets: every fuzz/fuzz_<name>.cpp defines LLVMFuzzerTestOneInput and has its seed
# corpus in fuzz/corpus/<name>/.
#
#  * ARCSWEEP_BUILD_FUZZERS=ON (clang): target fuzz_<name>, linked with libFuzzer. The top-level
#    CMakeLists already compiles everything with -fsanitize=fuzzer-no-link,address,undefined.
#    Run it as: build-fuzz/fuzz/fuzz_<name> -max_total_time=60 <a copy of its corpus>
#  * otherwise (gcc or clang): target fuzz_<name>_replay, the same source with replay_main.cpp,
#    which runs each input of the corpus once; ctest runs it as fuzz_replay_<name>, so every
#    corpus file (and every regression input added to it) is checked by every build, under
#    ARCSWEEP_SANITIZE too.
file(GLOB ARCSWEEP_FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)

foreach(source IN LISTS ARCSWEEP_FUZZ_SOURCES)
  get_filename_component(name ${source} NAME_WE)          # fuzz_curves_parser
  string(REGEX REPLACE "^fuzz_" "" short ${name})          # curves_parser
  set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${short})
  if(NOT IS_DIRECTORY ${corpus})
    message(WARNING "fuzz target ${name} has no seed corpus directory ${corpus}")
  endif()

  if(ARCSWEEP_BUILD_FUZZERS)
    add_executable(${name} ${source})
    target_link_libraries(${name} PRIVATE arcsweep::kernel arcsweep::arrangement arcsweep_arrangement_internal arcsweep::approx arcsweep::render arcsweep_warnings)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    set(runner ${name})
    set(runner_args -runs=0)  # libFuzzer: run the given inputs once, no mutation
  else()
    add_executable(${name}_replay ${source} ${CMAKE_CURRENT_SOURCE_DIR}/replay_main.cpp)
    target_link_libraries(${name}_replay PRIVATE arcsweep::kernel arcsweep::arrangement arcsweep_arrangement_internal arcsweep::approx arcsweep::render arcsweep_warnings)
    set(runner ${name}_replay)
    set(runner_args)
  endif()

  if(ARCSWEEP_BUILD_TESTS AND IS_DIRECTORY ${corpus})
    add_test(NAME fuzz_replay_${short} COMMAND ${runner} ${runner_args} ${corpus})
  endif()
endforeach()
