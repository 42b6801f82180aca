#!/usr/bin/env bash
# Builds and tests everything, in three stages:
#   1. Release build in build/, ctest (unit tests, CLI tests, fuzz corpus replay), then the
#      installed package: the README's example built against it (scripts/package/check.sh);
#   2. AddressSanitizer + UBSan build (gcc, Debug) in build-asan/, ctest; then a ThreadSanitizer
#      build in build-tsan/ of the libraries and the concurrent-readers tests (tests/threads/);
#   3. clang libFuzzer build in build-fuzz/, every fuzz target run for a few seconds over a copy of
#      its seed corpus; a crash fails the script (the input is kept in build-fuzz/artifacts/).
# Stages 2 and 3 also check the sweep's invariants at every event (ARCSWEEP_SWEEP_CHECKS).
# Environment: ARCSWEEP_QUICK=1 runs stage 1 only; ARCSWEEP_JOBS=N parallel jobs (default nproc);
# ARCSWEEP_FUZZ_SECONDS=S seconds per fuzz target (default 5); ARCSWEEP_FUZZ_SEED=N its seed (default 1,
# 0: random).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
# shellcheck source=scripts/deps.sh
source scripts/deps.sh
arcsweep_require_packages "${ARCSWEEP_PACKAGES_TEST[@]}"

jobs="${ARCSWEEP_JOBS:-$(nproc)}"
fuzz_seconds="${ARCSWEEP_FUZZ_SECONDS:-5}"
# A fixed seed by default, so that a commit's CI result is reproducible (two old approximation
# bugs in fuzz/known/ were found by random seeds in CI); ARCSWEEP_FUZZ_SEED=0 lets libFuzzer pick
# one, for exploration.
fuzz_seed="${ARCSWEEP_FUZZ_SEED:-1}"
summary=()
stage=""
started=$SECONDS

finish() {
  local status=$?
  echo
  echo "=== summary ($((SECONDS - started)) s)"
  if [ "${#summary[@]}" -gt 0 ]; then
    printf '  %s\n' "${summary[@]}"
  fi
  if [ "$status" -ne 0 ]; then
    echo "  FAILED: ${stage}"
  fi
  exit "$status"
}
trap finish EXIT

begin() {
  stage="$1"
  echo
  echo "=== ${stage}"
}

# ctest in build dir $1 (further arguments go to ctest); adds its "N% tests passed ..." line to the
# summary.
run_ctest() {
  local dir="$1" log="$1/ctest.log"
  shift
  ctest --test-dir "$dir" --output-on-failure "$@" 2>&1 | tee "$log"
  summary+=("${stage}: $(grep -E 'tests passed' "$log" | tail -n 1)")
}

begin "release build + tests (build/)"
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DARCSWEEP_BUILD_TESTS=ON -DARCSWEEP_BUILD_TOOLS=ON \
  -DARCSWEEP_BUILD_BENCH=ON
cmake --build build -j "$jobs"
run_ctest build

begin "installed package: the README's example through find_package and pkg-config"
scripts/package/check.sh build build/package-check
summary+=("${stage}: built and ran")

if [ "${ARCSWEEP_QUICK:-0}" = 1 ]; then
  summary+=("sanitizer and fuzz stages skipped (ARCSWEEP_QUICK=1)")
  exit 0
fi

begin "ASan + UBSan build + tests (build-asan/)"
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Debug -DARCSWEEP_SANITIZE=ON -DARCSWEEP_BUILD_TESTS=ON \
  -DARCSWEEP_BUILD_TOOLS=ON -DARCSWEEP_BUILD_BENCH=OFF -DARCSWEEP_SWEEP_CHECKS=ON
cmake --build build-asan -j "$jobs"
ASAN_OPTIONS="${ASAN_OPTIONS:-strict_string_checks=1:detect_stack_use_after_return=1}" \
UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1}" \
  run_ctest build-asan -LE 'cgal|slow'  # the CGAL oracle and the heaviest property tests ran in Release above

begin "ThreadSanitizer build + the concurrent-readers tests (build-tsan/)"
cmake -S . -B build-tsan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DARCSWEEP_TSAN=ON -DARCSWEEP_BUILD_TESTS=ON \
  -DARCSWEEP_BUILD_TOOLS=OFF -DARCSWEEP_BUILD_BENCH=OFF
cmake --build build-tsan -j "$jobs" --target arcsweep_thread_tests
TSAN_OPTIONS="${TSAN_OPTIONS:-halt_on_error=1:second_deadlock_stack=1}" run_ctest build-tsan -L threads

begin "libFuzzer build (build-fuzz/, clang)"
cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DARCSWEEP_BUILD_FUZZERS=ON -DARCSWEEP_BUILD_TESTS=OFF -DARCSWEEP_BUILD_TOOLS=OFF -DARCSWEEP_BUILD_BENCH=OFF \
  -DARCSWEEP_SWEEP_CHECKS=ON
cmake --build build-fuzz -j "$jobs"
mkdir -p build-fuzz/artifacts
for source in fuzz/fuzz_*.cpp; do
  name="$(basename "$source" .cpp)"
  short="${name#fuzz_}"
  begin "fuzz ${name} (${fuzz_seconds} s)"
  work="build-fuzz/corpus-run/${short}"
  rm -rf "$work"
  mkdir -p "$work"
  if [ -d "fuzz/corpus/${short}" ]; then
    cp -R "fuzz/corpus/${short}/." "$work/"
  fi
  dict=()
  if [ -f "fuzz/dict/${short}.dict" ]; then
    dict=("-dict=fuzz/dict/${short}.dict")
  fi
  log="build-fuzz/${name}.log"
  if ! "build-fuzz/fuzz/${name}" "${dict[@]}" -max_total_time="$fuzz_seconds" -seed="$fuzz_seed" -timeout=10 -rss_limit_mb=2048 \
      -artifact_prefix="build-fuzz/artifacts/${short}-" -print_final_stats=1 "$work" >"$log" 2>&1; then
    tail -n 40 "$log"
    echo "fuzz target ${name} failed; its input is in build-fuzz/artifacts/ (full log: ${log})" >&2
    exit 1
  fi
  summary+=("${stage}: $(grep -E '^Done [0-9]+ runs' "$log" | tail -n 1)")
done
stage="done"
