#!/usr/bin/env bash
# The main job on the bundled sample: installs what is missing, builds the arcsweep tool (Release,
# in build/) and runs it on data/sample.curves. No arguments.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
# shellcheck source=scripts/deps.sh
source scripts/deps.sh
arcsweep_require_packages "${ARCSWEEP_PACKAGES_DEMO[@]}"

jobs="${ARCSWEEP_JOBS:-$(nproc)}"
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j "$jobs" --target arcsweep

echo
echo "$ build/tools/arcsweep check data/sample.curves --json"
build/tools/arcsweep check data/sample.curves --json
