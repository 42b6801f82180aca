# The render layer's tests: their own executable (they need a GL context and, for the reference
# pictures, rsvg-convert from Debian's librsvg2-bin).
add_executable(arcsweep_render_tests ../main.cpp test_render.cpp)
target_link_libraries(arcsweep_render_tests PRIVATE arcsweep::render arcsweep::approx Catch2::Catch2 arcsweep_warnings)
target_compile_definitions(arcsweep_render_tests PRIVATE ARCSWEEP_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           ARCSWEEP_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}")
add_test(NAME render COMMAND arcsweep_render_tests)
set_tests_properties(render PROPERTIES LABELS render)
