#!/usr/bin/env bash
# The main job on the bundled sample: installs what is missing, builds the arcsweep tool (Release,
# in build/), draws the bundled tiger five ways with headless OpenGL (out/tiger-<method>.png) and
# compares each picture with rsvg-convert's (`arcsweep demo`); then checks data/sample.curves,
# builds its exact arrangement and draws it to out/sample-arrangement.svg, approximates the seed's
# spiral by certified biarcs, arranges that and cuts its filled region into pseudo-trapezoids
# (out/spiral-trapezoids.svg). No arguments.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
# shellcheck source=scripts/deps.sh
source scripts/deps.sh
arcsweep_require_packages "${ARCSWEEP_PACKAGES_DEMO[@]}"

jobs="${ARCSWEEP_JOBS:-$(nproc)}"
# The demo needs neither the tests nor the benchmarks (nor their CGAL/Catch2 packages).
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DARCSWEEP_BUILD_TESTS=OFF -DARCSWEEP_BUILD_BENCH=OFF >/dev/null
cmake --build build -j "$jobs" --target arcsweep
mkdir -p out

run() {
  echo
  echo "$ $*"
  "$@"
}
# The tiger by stencil-arcs, stencil-lines, trapezoids, triangles and triangles-glu, each against
# the reference rasterizer.
run build/tools/arcsweep demo --out out
run build/tools/arcsweep render data/tiger.svg --method trapezoids --piece-colours --size 512 -o out/tiger-trapezoid-pieces.png
run build/tools/arcsweep check data/sample.curves --json
run build/tools/arcsweep arrange data/sample.curves --json --validate --svg out/sample-arrangement.svg
run build/tools/arcsweep arrange data/venn.curves --svg out/venn-arrangement.svg
# The seed study's benchmark spiral: cubics -> certified biarcs (0.1) -> exact arrangement.
run build/tools/arcsweep approx data/spiral-high-winding.svg --biarc --tolerance 0.1 -o out/spiral-high-winding.curves --json
run build/tools/arcsweep arrange out/spiral-high-winding.curves --json --svg out/spiral-arrangement.svg
# ... and its filled region (the path's own fill rule) cut into pseudo-trapezoids, each drawn in
# its own colour; then flattened to segments, which also gives triangles.
run build/tools/arcsweep decompose data/spiral-high-winding.svg --biarc --tolerance 0.1 --svg out/spiral-trapezoids.svg
run build/tools/arcsweep decompose data/spiral-high-winding.svg --lines --tolerance 0.1 --json
run build/tools/arcsweep decompose data/venn.curves --fill-rule evenodd --svg out/venn-trapezoids.svg
echo
echo "pictures: out/tiger-<method>.png (five methods), out/tiger-reference.png, out/tiger-trapezoid-pieces.png,"
echo "          out/sample-arrangement.svg, out/venn-arrangement.svg, out/spiral-arrangement.svg,"
echo "          out/spiral-trapezoids.svg, out/venn-trapezoids.svg"
