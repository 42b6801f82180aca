# The arcsweep command-line tool (docs/design.md, "Command-line tool").
find_package(CLI11 REQUIRED CONFIG)

add_executable(arcsweep arcsweep.cpp common.cpp cmd_approx.cpp cmd_arrange.cpp cmd_boolean.cpp cmd_check.cpp cmd_decompose.cpp
               cmd_render.cpp cmd_demo.cpp cmd_bench.cpp render_common.cpp progress.cpp)
target_compile_definitions(arcsweep PRIVATE ARCSWEEP_VERSION="${PROJECT_VERSION}"
                           ARCSWEEP_DATA_DIR="${PROJECT_SOURCE_DIR}/data" ARCSWEEP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(arcsweep PRIVATE arcsweep::kernel arcsweep::arrangement arcsweep::approx arcsweep::render CLI11::CLI11
                      arcsweep_warnings)
