# The render layer's tests: their own executable (they need a GL context and, for the reference
# pictures, rsvg-convert from Debian's librsvg2-bin).
add_executable(arcsweep_render_tests ../main.cpp test_render.cpp)
target_link_libraries(arcsweep_render_tests PRIVATE arcsweep::render arcsweep::approx Catch2::Catch2 arcsweep_warnings)
target_compile_definitions(arcsweep_render_tests PRIVATE ARCSWEEP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           ARCSWEEP_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}")
add_test(NAME render COMMAND arcsweep_render_tests)
# In sanitizer builds, leak detection is off for the tests that make GL contexts: Mesa keeps
# allocations until the process ends, some made from llvmpipe's JIT code, whose stacks
# LeakSanitizer cannot attribute to a library (so no suppression file can name them). The rest of
# the suite keeps leak detection.
set(ARCSWEEP_GL_TEST_ENV "LSAN_OPTIONS=detect_leaks=0" PARENT_SCOPE)
set_tests_properties(render PROPERTIES LABELS render ENVIRONMENT "LSAN_OPTIONS=detect_leaks=0")
