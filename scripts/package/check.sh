#!/usr/bin/env bash
# Installs the libraries from a configured build folder into a fresh prefix and builds the
# README's ```cpp example against that prefix as a separate project, once through
# find_package(arcsweep) and once through pkg-config, then runs both; then builds it once more in a
# parent project that vendors the source tree (add_subdirectory), which must add no tests and keep
# the parent's build type.
#   scripts/package/check.sh BUILD_DIR [WORK_DIR]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="$1"
work="${2:-$build/package-check}"
rm -rf "$work"
mkdir -p "$work"
work="$(cd "$work" && pwd)"  # absolute: the consumer's configure runs elsewhere
cmake --install "$build" --prefix "$work/prefix" >/dev/null
# The first ```cpp block of the README, verbatim.
awk '/^```cpp$/ {inside = 1; next} /^```$/ && inside {exit} inside {print}' "$root/README.md" >"$work/example.cpp"
if [ ! -s "$work/example.cpp" ]; then
  echo "package check: no \`\`\`cpp block in README.md" >&2
  exit 1
fi
# Nothing of the test or benchmark world may reach the consumer.
if grep -rqiE 'cgal|catch2|boost' "$work/prefix/lib"/cmake/arcsweep/*.cmake "$work/prefix/lib/pkgconfig"/*.pc; then
  echo "package check: the installed package mentions CGAL, Catch2 or Boost" >&2
  exit 1
fi
PKG_CONFIG_PATH="$work/prefix/lib/pkgconfig${PKG_CONFIG_PATH:+:$PKG_CONFIG_PATH}" \
  cmake -S "$root/scripts/package/consumer" -B "$work/consumer" -DCMAKE_PREFIX_PATH="$work/prefix" \
  -DEXAMPLE_SOURCE="$work/example.cpp" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$work/consumer" -j "${ARCSWEEP_JOBS:-2}" >/dev/null
for exe in example_cmake example_pkgconfig; do
  echo "--- $exe"
  "$work/consumer/$exe"
done

# As a subproject: its own build of the libraries, in the parent's build type (RelWithDebInfo here,
# which arcsweep's own default, Release, must not override).
cmake -S "$root/scripts/package/subproject" -B "$work/subproject" -DARCSWEEP_SOURCE="$root" \
  -DEXAMPLE_SOURCE="$work/example.cpp" -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build "$work/subproject" -j "${ARCSWEEP_JOBS:-2}" >/dev/null
tests="$(ctest --test-dir "$work/subproject" -N | sed -n 's/^Total Tests: //p')"
if [ "$tests" != 0 ]; then
  echo "package check: arcsweep as a subproject added $tests tests to the parent's ctest" >&2
  exit 1
fi
echo "--- example_subproject"
"$work/subproject/example_subproject"
