# Catch2 v2 tests: one executable from every tests/*.cpp (tests/main.cpp provides Catch's main),
# plus end-to-end tests of the arcsweep tool.
find_package(Catch2 REQUIRED)
# MPFR (found at the top level): the independent reference of the kernel tests (tests/reference.cpp)
# refines signs with it.

file(GLOB ARCSWEEP_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(arcsweep_tests ${ARCSWEEP_TEST_SOURCES})
target_link_libraries(arcsweep_tests PRIVATE arcsweep::kernel arcsweep::arrangement arcsweep_arrangement_internal arcsweep::approx arcsweep_cgal_oracle Catch2::Catch2 PkgConfig::ARCSWEEP_MPFR arcsweep_warnings)
# Tests read fixtures from the source tree (never from outside the repository).
target_compile_definitions(arcsweep_tests PRIVATE ARCSWEEP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_subdirectory(threads)  # readers on many threads (also built alone under ThreadSanitizer)
add_subdirectory(render)  # the render layer: its own executable (GL context, rsvg-convert)
# The CGAL differential tests (label "cgal") and the heaviest property tests (tag [slow], label
# "slow") are their own ctest entries so that the sanitizer stage (Debug, ~20x slower) can leave
# them out; scripts/test.sh runs every entry in the Release stage.
add_test(NAME unit COMMAND arcsweep_tests "~[cgal]~[slow]")
add_test(NAME cgal_differential COMMAND arcsweep_tests "[cgal]")
set_tests_properties(cgal_differential PROPERTIES LABELS cgal)
add_test(NAME slow_properties COMMAND arcsweep_tests "[slow]")
set_tests_properties(slow_properties PROPERTIES LABELS slow)

# ---- the command-line tool -------------------------------------------------------------------
# Each test runs the built binary through cli_expect.cmake, which checks the exit code and
# matches stdout / stderr against regular expressions. Arguments are separated by '|'.
if(TARGET arcsweep)
  function(arcsweep_cli_test name)
    cmake_parse_arguments(T "" "ARGS;RC;STDOUT;STDERR;EXE" "" ${ARGN})
    if(NOT T_EXE)
      set(T_EXE $<TARGET_FILE:arcsweep>)
    endif()
    add_test(NAME cli_${name}
             COMMAND ${CMAKE_COMMAND} "-DEXE=${T_EXE}" "-DARGS=${T_ARGS}" "-DEXPECT_RC=${T_RC}"
                     "-DEXPECT_STDOUT=${T_STDOUT}" "-DEXPECT_STDERR=${T_STDERR}"
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_expect.cmake)
  endfunction()

  set(sample ${PROJECT_SOURCE_DIR}/data/sample.curves)
  set(bad ${CMAKE_CURRENT_SOURCE_DIR}/data)
  arcsweep_cli_test(check_sample ARGS "check|${sample}" RC 0
                    STDOUT "records +15\nsegments +11\narcs +2\ncircles +1\nskipped +1 " STDERR "^$")
  arcsweep_cli_test(check_sample_json ARGS "check|${sample}|--json" RC 0
                    STDOUT "^{\"file\": \"[^\"]*sample.curves\", \"records\": 15, \"segments\": 11, \"arcs\": 2, \"circles\": 1, \"skipped\": 1}\n$"
                    STDERR "^$")
  arcsweep_cli_test(check_field_count ARGS "check|${bad}/bad_field_count.curves" RC 1 STDOUT "^$"
                    STDERR "^arcsweep: [^\n]*bad_field_count.curves:4: wrong number of fields for S [^\n]*expected 4 numbers, got 3\n$")
  arcsweep_cli_test(check_bad_number ARGS "check|${bad}/bad_number.curves|--json" RC 1 STDOUT "^$"
                    STDERR "^arcsweep: [^\n]*bad_number.curves:3: field y1 of A: \"2,5\" is not a decimal number\n$")
  # A mid point on an end: collinear with distinct ends, so a segment (docs/format.md).
  arcsweep_cli_test(check_mid_on_end ARGS "check|${bad}/mid_on_end.curves|--json" RC 0
                    STDOUT "\"segments\": 1, \"arcs\": 0, \"circles\": 0, \"skipped\": 0}")
  arcsweep_cli_test(check_missing_file ARGS "check|${bad}/no_such_file.curves" RC 1 STDOUT "^$"
                    STDERR "^arcsweep: [^\n]*no_such_file.curves: cannot open file")
  # Counts confirmed against CGAL by test_arrangement_cgal.cpp ("the bundled samples").
  arcsweep_cli_test(arrange_sample_json ARGS "arrange|${sample}|--json|--validate" RC 0
                    STDOUT "^{\"file\": \"[^\"]*sample.curves\", \"curves\": 14, \"skipped\": 1, \"vertices\": 22, \"edges\": 27, \"faces\": 10, \"closed\": true, \"area_evenodd\": [0-9.]+, \"area_nonzero\": [0-9.]+, [^\n]*\"build_ms\": [0-9.e-]+, \"predicates\": [0-9]+, \"exact_fallbacks\": [0-9]+}\n$"
                    STDERR "warning: [^\n]*1 degenerate records skipped")
  arcsweep_cli_test(arrange_svg ARGS "arrange|${PROJECT_SOURCE_DIR}/data/venn.curves|--svg|${CMAKE_CURRENT_BINARY_DIR}/venn.svg" RC 0
                    STDOUT "vertices +25\nedges +39\nfaces +16")
  arcsweep_cli_test(arrange_open ARGS "arrange|${bad}/open.curves|--json" RC 0
                    STDOUT "\"closed\": false, \"area_evenodd\": null, \"area_nonzero\": null"
                    STDERR "warning: [^\n]*do not form closed paths")
  arcsweep_cli_test(arrange_bad_input ARGS "arrange|${bad}/bad_number.curves" RC 1 STDOUT "^$"
                    STDERR "^arcsweep: [^\n]*bad_number.curves:3: ")
  arcsweep_cli_test(arrange_help ARGS "arrange|--help" RC 0 STDOUT "--svg")
  # The region of two overlapping squares (area 7 nonzero, 6 even-odd: the hand figures of
  # two_squares.curves), written as cycles and arranged again.
  arcsweep_cli_test(arrange_region ARGS "arrange|${CMAKE_CURRENT_SOURCE_DIR}/data/two_squares.curves|--region|${CMAKE_CURRENT_BINARY_DIR}/squares-region.curves|--fill-rule|evenodd|--json" RC 0
                    STDOUT "\"area_evenodd\": 6, [^\n]*\"region\": {\"file\": \"[^\"]*squares-region.curves\", \"fill_rule\": \"evenodd\", \"cycles\": 2, \"holes\": 0}}\n$")
  arcsweep_cli_test(arrange_region_again ARGS "arrange|${CMAKE_CURRENT_BINARY_DIR}/squares-region.curves|--json" RC 0
                    STDOUT "\"closed\": true, \"area_evenodd\": 6, \"area_nonzero\": 6, \"area_positive\": 6, \"area_negative\": 0,")
  set_tests_properties(cli_arrange_region_again PROPERTIES DEPENDS cli_arrange_region)
  arcsweep_cli_test(arrange_region_svg ARGS "arrange|${CMAKE_CURRENT_SOURCE_DIR}/data/two_squares.curves|--region|${CMAKE_CURRENT_BINARY_DIR}/squares-region.svg" RC 0
                    STDOUT "region +[^\n]*squares-region.svg  \\(nonzero: 1 cycles, 0 holes\\)")
  arcsweep_cli_test(arrange_region_open ARGS "arrange|${CMAKE_CURRENT_SOURCE_DIR}/data/open.curves|--region|${CMAKE_CURRENT_BINARY_DIR}/x.curves" RC 1
                    STDERR "open.curves: the curves do not form closed paths, so no region is filled")
  # Boolean operations: two_squares.curves under even-odd is two L shapes (area 6); square_b.curves
  # is [1,3]^2, so the intersection is square_b without [1,2]^2 (area 3), the union under nonzero 7.
  arcsweep_cli_test(boolean_intersection ARGS "boolean|${bad}/two_squares.curves|${bad}/square_b.curves|--op|intersection|--fill-rule|evenodd|--json" RC 0
                    STDOUT "^{\"op\": \"intersection\", [^\n]*\"area\": 3, \"outer_boundaries\": 1, \"holes\": 0,")
  arcsweep_cli_test(boolean_one_operand ARGS "boolean|${bad}/two_squares.curves|-o|${CMAKE_CURRENT_BINARY_DIR}/squares-union.curves|--svg|${CMAKE_CURRENT_BINARY_DIR}/squares-union.svg" RC 0
                    STDOUT "^union of [^\n]*\narea +7\nboundary +1 outer, 0 holes; 0 arcs, 8 segments\n")
  arcsweep_cli_test(boolean_one_operand_again ARGS "arrange|${CMAKE_CURRENT_BINARY_DIR}/squares-union.curves|--json" RC 0
                    STDOUT "\"closed\": true, \"area_evenodd\": 7, \"area_nonzero\": 7,")
  set_tests_properties(cli_boolean_one_operand_again PROPERTIES DEPENDS cli_boolean_one_operand)
  # --pieces: A (two squares under nonzero, [0,2]^2 and [1,3]^2) against B ([1,3]^2): A alone
  # holds an L of area 3, A and B the square of area 4.
  arcsweep_cli_test(boolean_pieces ARGS "boolean|${bad}/two_squares.curves|${bad}/square_b.curves|--pieces|${CMAKE_CURRENT_BINARY_DIR}/boolean-squares-pieces.json" RC 0)
  arcsweep_cli_test(boolean_pieces_file EXE cat ARGS "${CMAKE_CURRENT_BINARY_DIR}/boolean-squares-pieces.json" RC 0
                    STDOUT "^{\"operands\": \\[{\"index\": 0, \"name\": \"A\"[^\n]*\n \"pieces\": \\[\n  {\"covering\": \\[0\\], \"area\": 3, \"outer_boundaries\": 1, \"holes\": 0, \"path\": \"M [^\n]*\n  {\"covering\": \\[0, 1\\], \"area\": 4, [^\n]*}\\]}\n$")
  set_tests_properties(cli_boolean_pieces_file PROPERTIES DEPENDS cli_boolean_pieces)
  # --snap: the L of area 3 (A xor B) has its corners on the half grid already. Tiger and lion
  # intersected, snapped to 0.5 (arcs flattened): the written file, arranged again, is closed and
  # has nothing of negative winding (test_snap.cpp checks winding 0 or 1 and the areas).
  arcsweep_cli_test(boolean_snap ARGS "boolean|${bad}/two_squares.curves|${bad}/square_b.curves|--op|xor|--snap|0.5|--json" RC 0
                    STDOUT "\"area\": 3,[^\n]*\"snap\": {\"grid\": 0.5, \"area\": 3, \"outer_boundaries\": 1, \"holes\": 0, \"segments\": 6, \"hot_pixels\": 6, \"flattened\": false}")
  arcsweep_cli_test(boolean_snap_arcs ARGS "boolean|${PROJECT_SOURCE_DIR}/data/tiger.svg|${PROJECT_SOURCE_DIR}/data/lion.svg|--op|intersection|--tolerance|0.1|--snap|0.5|-o|${CMAKE_CURRENT_BINARY_DIR}/tiger-lion-snapped.curves|--json|--quiet" RC 0
                    STDOUT "\"snap\": {\"grid\": 0.5, \"area\": [0-9.]+, [^\n]*\"flattened\": true}")
  arcsweep_cli_test(boolean_snap_arcs_again ARGS "arrange|${CMAKE_CURRENT_BINARY_DIR}/tiger-lion-snapped.curves|--json" RC 0
                    STDOUT "\"closed\": true, \"area_evenodd\": [0-9.]+, \"area_nonzero\": [0-9.]+, \"area_positive\": [0-9.]+, \"area_negative\": 0,")
  set_tests_properties(cli_boolean_snap_arcs_again PROPERTIES DEPENDS cli_boolean_snap_arcs)
  arcsweep_cli_test(boolean_snap_zero ARGS "boolean|${bad}/two_squares.curves|--snap|0" RC 2 STDERR "--snap: must be a positive finite number, not 0")
  arcsweep_cli_test(boolean_snap_too_fine ARGS "boolean|${bad}/two_squares.curves|--snap|1e-300" RC 1
                    STDERR "the grid step 1e-300 is too fine for the point \\(0, 2\\): more than 2\\^50 steps from the origin")
  arcsweep_cli_test(boolean_open ARGS "boolean|${bad}/square_b.curves|${bad}/open.curves" RC 1 STDOUT "^$"
                    STDERR "open.curves: B: its curves are not closed \\(4 vertices where its curve ends do not pair up")
  arcsweep_cli_test(boolean_needs_b ARGS "boolean|${bad}/square_b.curves|--op|xor" RC 2 STDERR "xor needs two operands")
  arcsweep_cli_test(boolean_svg ARGS "boolean|${PROJECT_SOURCE_DIR}/data/self_intersecting_path.svg|${PROJECT_SOURCE_DIR}/data/venn.curves|--op|xor|--lines|--tolerance|0.5|--json|--quiet" RC 0
                    STDOUT "\"op\": \"xor\", [^\n]*\"area\": [0-9]")
  arcsweep_cli_test(boolean_help ARGS "boolean|--help" RC 0 STDOUT "--op")
  arcsweep_cli_test(version ARGS "--version" RC 0 STDOUT "^arcsweep ${PROJECT_VERSION}\n$")
  arcsweep_cli_test(help ARGS "--help" RC 0 STDOUT "check")
  arcsweep_cli_test(check_help ARGS "check|--help" RC 0 STDOUT "--json")
  arcsweep_cli_test(no_subcommand ARGS "" RC 2 STDERR "a subcommand is required")
  arcsweep_cli_test(unknown_subcommand ARGS "frobnicate" RC 2)
  arcsweep_cli_test(check_without_file ARGS "check" RC 2 STDERR "FILE")
  arcsweep_cli_test(check_unknown_option ARGS "check|${sample}|--bogus" RC 2)
endif()

# ---- arcsweep approx -------------------------------------------------------------------------
if(TARGET arcsweep)
  set(svg ${PROJECT_SOURCE_DIR}/data)
  set(out ${CMAKE_CURRENT_BINARY_DIR})
  arcsweep_cli_test(approx_spiral_biarc ARGS "approx|${svg}/spiral-low-winding.svg|--biarc|--tolerance|0.1|-o|${out}/spiral_biarc.curves|--json" RC 0
                    STDOUT "^{\"file\": [^\n]*\"paths\": 1, \"input_curves\": {\"total\": 6, \"lines\": 1, \"quadratics\": 0, \"cubics\": 5,[^\n]*\"arcs\": [0-9]+, \"segments\": [0-9]+,[^\n]*\"max_error\": 0\\.0[0-9]*(e-[0-9]+)?, [^\n]*\"uncertified\": 0,")
  arcsweep_cli_test(approx_output_checks ARGS "check|${out}/spiral_biarc.curves" RC 0 STDOUT "skipped +0 ")
  set_tests_properties(cli_approx_output_checks PROPERTIES DEPENDS cli_approx_spiral_biarc)
  arcsweep_cli_test(approx_lines_table ARGS "approx|${svg}/spiral-low-winding.svg|--lines|--tolerance|0.1|-o|${out}/spiral_lines.curves" RC 0
                    STDOUT "arcs +0\nsegments +[0-9]+\n" STDERR "^$")
  arcsweep_cli_test(approx_angle ARGS "approx|${svg}/spiral-low-winding.svg|--angle-deg|2|-o|${out}/spiral_angle.curves" RC 0)
  arcsweep_cli_test(approx_needs_method ARGS "approx|${svg}/spiral-low-winding.svg|--tolerance|0.1|-o|${out}/x.curves" RC 2
                    STDERR "one of --biarc")
  arcsweep_cli_test(approx_needs_tolerance ARGS "approx|${svg}/spiral-low-winding.svg|--biarc|-o|${out}/x.curves" RC 2
                    STDERR "tolerance")
  arcsweep_cli_test(approx_methods_exclusive ARGS "approx|${svg}/spiral-low-winding.svg|--biarc|--lines|--tolerance|1|-o|${out}/x.curves" RC 2)
  arcsweep_cli_test(approx_bad_tolerance ARGS "approx|${svg}/spiral-low-winding.svg|--biarc|--tolerance|-1|-o|${out}/x.curves" RC 1
                    STDERR "^arcsweep: [^\n]*spiral-low-winding.svg:[0-9]+: tolerance must be a positive finite number\n$")
  arcsweep_cli_test(approx_malformed_path ARGS "approx|${CMAKE_CURRENT_SOURCE_DIR}/data/bad_path.svg|--biarc|--tolerance|1|-o|${out}/x.curves" RC 1
                    STDOUT "^$" STDERR "^arcsweep: [^\n]*bad_path.svg:4: path data, column 9: expected a number, found 'x'\n$")
  arcsweep_cli_test(approx_missing_file ARGS "approx|${svg}/no_such.svg|--biarc|--tolerance|1|-o|${out}/x.curves" RC 1
                    STDERR "no_such.svg: cannot open file")
endif()

# ---- arcsweep decompose ----------------------------------------------------------------------
if(TARGET arcsweep)
  set(squares ${CMAKE_CURRENT_SOURCE_DIR}/data/two_squares.curves)
  # The figures of two_squares.curves follow by hand from its comment.
  arcsweep_cli_test(decompose_squares_nonzero ARGS "decompose|${squares}|--json" RC 0
                    STDOUT "^{\"file\": [^\n]*\"paths\": 1, \"fill_rule\": \"nonzero\",[^\n]*\"trapezoids\": 3, [^\n]*\"triangles\": 6, \"area\": 7, \"area_faces\": 7,[^\n]*\"build_ms\": [0-9.e-]+}\n$"
                    STDERR "^$")
  arcsweep_cli_test(decompose_squares_trapezoid_rule ARGS "decompose|${squares}|--triangles|trapezoids|--json" RC 0
                    STDOUT "\"triangle_method\": \"trapezoids\", \"triangles\": 6, \"area\": 7,")
  arcsweep_cli_test(decompose_export ARGS "decompose|${squares}|--export|${out}/squares-pieces.json" RC 0
                    STDOUT "trapezoids +3 ")
  arcsweep_cli_test(decompose_export_contents ARGS "decompose|${squares}|--export|/dev/stdout" RC 0
                    STDOUT "\"format\": \"arcsweep-decomposition-1\"[^\n]*\n[^\n]*\"fill_rule\": \"nonzero\"[^\n]*\n \"trapezoids\": \\[\n  {\"x\": \\[0, 1\\], \"bottom\": {\"kind\": \"segment\", \"from\": \\[0, 0\\], \"to\": \\[1, 0\\]}, \"top\": {\"kind\": \"segment\", \"from\": \\[0, 2\\], \"to\": \\[1, 2\\]}}")
  arcsweep_cli_test(decompose_export_unwritable ARGS "decompose|${squares}|--export|/no/such/dir/x.json" RC 1
                    STDERR "x.json: cannot write file")
  arcsweep_cli_test(decompose_squares_evenodd ARGS "decompose|${squares}|--fill-rule|evenodd|--json" RC 0
                    STDOUT "\"fill_rule\": \"evenodd\",[^\n]*\"area\": 6, ")
  arcsweep_cli_test(decompose_spiral_svg ARGS "decompose|${svg}/spiral-low-winding.svg|--biarc|--tolerance|0.1|--svg|${out}/spiral-pieces.svg" RC 0
                    STDOUT "paths +1  \\(fill rule per-path\\)\n[^\n]*\ntrapezoids +[1-9][0-9]*[^\n]*\ntriangles +n/a \\(arcs\\)")
  arcsweep_cli_test(decompose_open ARGS "decompose|${bad}/open.curves" RC 1 STDOUT "^$"
                    STDERR "open.curves: the curves do not form closed paths")
  arcsweep_cli_test(decompose_svg_needs_tolerance ARGS "decompose|${svg}/spiral-low-winding.svg" RC 2 STDERR "tolerance")
  arcsweep_cli_test(decompose_bad_rule ARGS "decompose|${squares}|--fill-rule|odd" RC 2 STDERR "fill-rule")
  arcsweep_cli_test(decompose_help ARGS "decompose|--help" RC 0 STDOUT "--fill-rule")
endif()

# ---- arcsweep render and demo ----------------------------------------------------------------
if(TARGET arcsweep)
  set(shapes ${CMAKE_CURRENT_SOURCE_DIR}/render/data)
  arcsweep_cli_test(render_trapezoids ARGS "render|${shapes}/hole.svg|--size|100|-o|${out}/hole.png" RC 0
                    STDOUT "method +trapezoids [^\n]*\nprimitives +0 triangles, [1-9][0-9]* quads \\([0-9]+ GL triangles\\); coverage [0-9.]+ \\(curved [0-9.]+\\)\nGL +[^\n]+\npicture +[^\n]*hole.png  100x100, [1-9]x MSAA\n"
                    STDERR "^$")
  arcsweep_cli_test(render_json ARGS "render|${shapes}/star.svg|--method|stencil-arcs|--size|64x32|--msaa|1|--fill-rule|nonzero|--json|-o|${out}/star.png" RC 0
                    STDOUT "^{\"file\": [^\n]*\"method\": \"stencil-arcs\", \"fill_rule\": \"nonzero\", \"width\": 64, \"height\": 32, \"msaa\": 1, [^\n]*\"renderer\": \"[^\"]+\", \"version\": \"[^\"]+\", \"timing\": \"(wall|timer-query)\", [^\n]*\"draw_ms\": [0-9.e-]+, [^\n]*}\n$")
  arcsweep_cli_test(render_missing_file ARGS "render|${shapes}/no_such.svg|-o|${out}/x.png" RC 1 STDOUT "^$"
                    STDERR "^arcsweep: [^\n]*no_such.svg: cannot open file\n$")
  arcsweep_cli_test(render_malformed_svg ARGS "render|${CMAKE_CURRENT_SOURCE_DIR}/data/bad_path.svg|-o|${out}/x.png" RC 1 STDOUT "^$"
                    STDERR "^arcsweep: [^\n]*bad_path.svg:4: path data, column 9: expected a number, found 'x'\n$")
  arcsweep_cli_test(render_unknown_method ARGS "render|${shapes}/hole.svg|--method|raytrace|-o|${out}/x.png" RC 2 STDERR "method")
  arcsweep_cli_test(render_size_zero ARGS "render|${shapes}/hole.svg|--size|0|-o|${out}/x.png" RC 1 STDOUT "^$"
                    STDERR "^arcsweep: --size 0: a picture needs at least one pixel a side\n$")
  arcsweep_cli_test(render_size_malformed ARGS "render|${shapes}/hole.svg|--size|12y4|-o|${out}/x.png" RC 2 STDERR "expected W or WxH")
  arcsweep_cli_test(render_size_too_big ARGS "render|${shapes}/hole.svg|--size|100000|-o|${out}/x.png" RC 1 STDOUT "^$"
                    STDERR "^arcsweep: [^\n]*hole.svg: picture size 100000x100000 exceeds this GL's largest framebuffer, [0-9]+ pixels a side\n$")
  arcsweep_cli_test(render_msaa_64 ARGS "render|${shapes}/hole.svg|--msaa|64|-o|${out}/x.png" RC 1 STDOUT "^$"
                    STDERR "^arcsweep: [^\n]*hole.svg: --msaa 64: this GL allows 1 to [0-9]+ samples\n$")
  arcsweep_cli_test(render_unwritable ARGS "render|${shapes}/hole.svg|--size|16|-o|/no/such/dir/x.png" RC 1 STDERR "x.png: cannot write file")
  arcsweep_cli_test(render_positive_stencil ARGS "render|${shapes}/hole.svg|--method|stencil-lines|--fill-rule|positive|-o|${out}/x.png" RC 2
                    STDERR "fill-rule")
  arcsweep_cli_test(render_help ARGS "render|--help" RC 0 STDOUT "--method")
  arcsweep_cli_test(demo ARGS "demo|--out|${out}/demo|--size|256" RC 0
                    STDOUT "GL: +[^\n]+\nreference: rsvg-convert[^\n]*\n\nmethod +primitives +ms/frame +differ +picture\nstencil-arcs +[^\n]+ %  [^\n]*tiger-stencil-arcs.png\nstencil-lines [^\n]+\ntrapezoids [^\n]+\ntriangles [^\n]+\ntriangles-glu [^\n]+ %  [^\n]*tiger-triangles-glu.png\n")
  arcsweep_cli_test(demo_help ARGS "demo|--help" RC 0 STDOUT "--out")
  set_tests_properties(cli_render_trapezoids cli_render_json cli_render_size_too_big cli_render_msaa_64 cli_render_unwritable
                       cli_demo PROPERTIES ENVIRONMENT "${ARCSWEEP_GL_TEST_ENV}")
endif()


# ---- arcsweep bench --------------------------------------------------------------------------
if(TARGET arcsweep)
  arcsweep_cli_test(bench_json ARGS "bench|${svg}/spiral-low-winding.svg|--sizes|64,128|--repeat|1|--squares|50|--batching|both|--json|${out}/bench.json|--progress" RC 0
                    STDOUT "GL: [^\n]*4x MSAA[^\n]*\n[^\n]*\n\n[^\n]*spiral-low-winding.svg\nmethod +64\\^2 +128\\^2 +coverage\nstencil-arcs +[0-9.]+ \\( *[0-9.]+x\\) +[0-9.]+ \\( *[0-9.]+x\\) +[0-9.]+x\nstencil-arcs \\(no batch\\) [^\n]+\n[^\n]*\n[^\n]*\ntrapezoids [^\n]+\ntriangles [^\n]+\ntriangles-glu [^\n]+\n\nsquares-50\n"
                    STDERR "arcsweep: bench: measure [1-9][0-9]?% 64x64 [^\n]*\n(arcsweep: bench: measure [^\n]*\n)*arcsweep: bench: measure 100% 128x128 squares-50 triangles-glu \\([0-9.]+ s\\)\n$")
  arcsweep_cli_test(bench_json_contents EXE ${CMAKE_COMMAND} ARGS "-E|cat|${out}/bench.json" RC 0
                    STDOUT "^{\"renderer\": \"[^\"]+\", \"version\": \"[^\"]+\", \"backend\": \"osmesa\", \"timing\": \"(wall|timer-query)\", \"msaa\": 4,\n \"results\": \\[\n  {\"file\": \"[^\"]*spiral-low-winding.svg\", \"method\": \"stencil-arcs\", \"batch\": true, \"size\": 64, \"msaa\": 4, \"ms\": [0-9.e-]+, \"floor_ms\": [0-9.e-]+, \"primitives\": [0-9]+,[^\n]*\n[^]]*\\],\n \"preprocessing\": \\[\n  {\"file\": [^\n]*\"approx_ms\": [0-9.e-]+, \"arrange_decompose_ms\": [0-9.e-]+, \"tessellate_ms\": [0-9.e-]+,")
  set_tests_properties(cli_bench_json_contents PROPERTIES DEPENDS cli_bench_json)
  arcsweep_cli_test(bench_unknown_method ARGS "bench|${svg}/spiral-low-winding.svg|--methods|trapezoids,raytrace" RC 2 STDERR "unknown method raytrace")
  arcsweep_cli_test(bench_bad_size ARGS "bench|${svg}/spiral-low-winding.svg|--sizes|64,0" RC 2 STDERR "--sizes: 0 is not a positive width")
  arcsweep_cli_test(bench_no_input ARGS "bench" RC 2 STDERR "no input")
  arcsweep_cli_test(bench_missing_file ARGS "bench|${svg}/no_such.svg" RC 1 STDERR "no_such.svg: cannot open file")
  arcsweep_cli_test(bench_help ARGS "bench|--help" RC 0 STDOUT "--sizes")
  arcsweep_cli_test(bench_plot ARGS "bench|${svg}/spiral-low-winding.svg|--sizes|32,64|--repeat|1|--methods|trapezoids,triangles|--plot|${out}/bench.png" RC 0
                    STDOUT "trapezoids +[0-9.]+ ")
  arcsweep_cli_test(bench_plot_written EXE ${CMAKE_COMMAND} ARGS "-E|cat|${out}/bench.png" RC 0 STDOUT "^.PNG")
  set_tests_properties(cli_bench_plot_written PROPERTIES DEPENDS cli_bench_plot)
  set_tests_properties(cli_bench_json cli_bench_plot PROPERTIES ENVIRONMENT "${ARCSWEEP_GL_TEST_ENV}")
endif()

# ---- progress and --quiet --------------------------------------------------------------------
# --progress: plain lines on stderr (a whole 10 % step each, and every stage's 100 %), stdout
# untouched; without it and with stderr not a terminal (as under ctest), nothing but warnings;
# --quiet: not even those, errors and exit codes unchanged.
if(TARGET arcsweep)
  set(progress_input ${out}/progress-squares.curves)
  add_test(NAME cli_progress_input COMMAND ${CMAKE_COMMAND} -DOUT=${progress_input} -P ${CMAKE_CURRENT_SOURCE_DIR}/progress_input.cmake)
  set_tests_properties(cli_progress_input PROPERTIES FIXTURES_SETUP progress_input)
  set(line "arcsweep: arrange: [a-z]+ [0-9]+% \\([0-9.]+ s\\)\n")  # one progress line
  arcsweep_cli_test(arrange_progress ARGS "arrange|${progress_input}|--json|--progress" RC 0
                    STDOUT "^{\"file\": [^\n]*\"vertices\": [0-9]+, [^\n]*\"closed\": true, [^\n]*}\n$"
                    STDERR "^arcsweep: arrange: read 100% [^\n]*\n(${line})*arcsweep: arrange: sweep [1-9][0-9]?% [^\n]*\n(${line})*arcsweep: arrange: sweep 100% [^\n]*\n(${line})*arcsweep: arrange: areas 100% \\([0-9.]+ s\\)\n$")
  arcsweep_cli_test(arrange_progress_only_lines ARGS "arrange|${progress_input}|--progress" RC 0
                    STDOUT "^file +[^\n]*\n" STDERR "^(${line})+$")
  arcsweep_cli_test(arrange_no_progress ARGS "arrange|${progress_input}|--json" RC 0
                    STDOUT "^{\"file\": [^\n]*}\n$" STDERR "^$")
  arcsweep_cli_test(arrange_open_warning_only ARGS "arrange|${bad}/open.curves|--json" RC 0
                    STDERR "^arcsweep: warning: [^\n]*open.curves: the curves do not form closed paths[^\n]*\n$")
  arcsweep_cli_test(arrange_open_quiet ARGS "arrange|${bad}/open.curves|--json|--quiet" RC 0
                    STDOUT "\"closed\": false, \"area_evenodd\": null" STDERR "^$")
  arcsweep_cli_test(arrange_open_quiet_progress ARGS "arrange|${bad}/open.curves|--json|--quiet|--progress" RC 0
                    STDOUT "^{\"file\": [^\n]*}\n$" STDERR "^(${line})+$")
  arcsweep_cli_test(arrange_quiet_error ARGS "arrange|${bad}/bad_number.curves|--quiet" RC 1 STDOUT "^$"
                    STDERR "^arcsweep: [^\n]*bad_number.curves:3: [^\n]*\n$")
  arcsweep_cli_test(arrange_progress_error ARGS "arrange|${bad}/bad_number.curves|--progress|--json" RC 1 STDOUT "^$"
                    STDERR "^arcsweep: [^\n]*bad_number.curves:3: [^\n]*\n$")
  arcsweep_cli_test(arrange_progress_missing ARGS "arrange|${bad}/no_such_file.curves|--progress" RC 1 STDOUT "^$"
                    STDERR "^arcsweep: [^\n]*no_such_file.curves: cannot open file")
  arcsweep_cli_test(check_progress ARGS "check|${progress_input}|--json|--progress" RC 0
                    STDOUT "^{\"file\": [^\n]*\"segments\": 3600, [^\n]*}\n$" STDERR "arcsweep: check: read 100% ")
  arcsweep_cli_test(decompose_progress ARGS "decompose|${progress_input}|--json|--progress" RC 0
                    STDOUT "^{\"file\": [^\n]*}\n$"
                    STDERR "arcsweep: decompose: sweep 100% [^\n]*\n(arcsweep[^\n]*\n)*arcsweep: decompose: decompose 100% [^\n]*\n(arcsweep[^\n]*\n)*arcsweep: decompose: unmerged 100% [^\n]*\narcsweep: decompose: triangles 100% [^\n]*\n(arcsweep[^\n]*\n)*arcsweep: decompose: areas 100% [^\n]*\n$")
  arcsweep_cli_test(decompose_svg_progress ARGS "decompose|${svg}/tiger.svg|--lines|--tolerance|1|--json|--progress" RC 0
                    STDOUT "^{\"file\": [^\n]*}\n$"
                    STDERR "arcsweep: decompose: approx [1-9][0-9]?% [^\n]*\n(arcsweep[^\n]*\n)*arcsweep: decompose: approx 100% [^\n]*\n(arcsweep[^\n]*\n)*arcsweep: decompose: paths 100% [^\n]*\n$")
  arcsweep_cli_test(decompose_svg_quiet ARGS "decompose|${svg}/tiger.svg|--lines|--tolerance|1|--json|--quiet" RC 0
                    STDOUT "^{\"file\": [^\n]*}\n$" STDERR "^$")
  arcsweep_cli_test(approx_progress ARGS "approx|${svg}/spiral-low-winding.svg|--biarc|--tolerance|0.1|-o|${out}/spiral-progress.curves|--json|--progress" RC 0
                    STDOUT "^{\"file\": [^\n]*}\n$"
                    STDERR "^arcsweep: approx: read 100% [^\n]*\narcsweep: approx: approx [1-9][0-9]?% [^\n]*\n(arcsweep: approx: approx [0-9]+% [^\n]*\n)*arcsweep: approx: approx 100% [^\n]*\narcsweep: approx: write 100% [^\n]*\n$")
  arcsweep_cli_test(render_progress ARGS "render|${shapes}/hole.svg|--size|64|-o|${out}/hole-progress.png|--json|--progress" RC 0
                    STDOUT "^{\"file\": [^\n]*}\n$"
                    STDERR "arcsweep: render: approx 100% [^\n]*\n(arcsweep[^\n]*\n)*arcsweep: render: paths 100% [^\n]*\n(arcsweep[^\n]*\n)*arcsweep: render: draw 100% [^\n]*\narcsweep: render: write 100% [^\n]*\n$")
  set_tests_properties(cli_render_progress PROPERTIES ENVIRONMENT "${ARCSWEEP_GL_TEST_ENV}")
  set_tests_properties(cli_arrange_progress cli_arrange_progress_only_lines cli_arrange_no_progress cli_check_progress
                       cli_decompose_progress PROPERTIES FIXTURES_REQUIRED progress_input)
  # Every subcommand has both options in its --help.
  foreach(command check arrange approx decompose render demo bench)
    arcsweep_cli_test(${command}_help_progress ARGS "${command}|--help" RC 0 STDOUT "\n +--progress [^\n]*\n(.*\n)? +--quiet ")
  endforeach()
  # On a terminal (util-linux `script`, where there is one), a quick run prints no bar: only its
  # output and its warnings.
  find_program(ARCSWEEP_SCRIPT script)
  if(ARCSWEEP_SCRIPT)
    arcsweep_cli_test(arrange_terminal_quick EXE ${ARCSWEEP_SCRIPT}
                      ARGS "-qec|$<TARGET_FILE:arcsweep> arrange ${sample} --json|/dev/null" RC 0
                      STDOUT "^arcsweep: warning: [^\n]*degenerate records skipped[^\n]*\r?\n{\"file\": [^\n]*}\r?\n$")
  endif()
endif()
