#!/usr/bin/env bash
# The test command: set up, build, and run every test: unit, integration and
# browser tests on the Release build, then the unit and integration tests again
# under AddressSanitizer + UndefinedBehaviorSanitizer, and each libFuzzer
# target for a bounded time (CLICKER_FUZZ_SECONDS, default 20). Exits
# non-zero on any failure.
#
# The Release tests mostly wait (on browsers and real-time timers: about 45%
# of two cores), so the sanitizer build runs meanwhile at the lowest CPU
# priority (nice 19): it only takes the cycles the tests leave idle, and the
# kernel gives a test that wakes the CPU first. The same holds for the fuzz
# build during the sanitizer tests. CLICKER_TEST_SERIAL=1 runs every stage one
# after the other instead (for timing a stage alone).
set -euo pipefail
cd "$(dirname "$0")/.."

# Space first: at its peak a clean run holds about 5.7 GB of builds and 1.8 GB
# of test databases in the temporary folder (measured on a clean clone). A
# disk that fills mid-run can stall the machine rather than fail a test, so
# a run that cannot fit says so now.
free_gb() { df --output=avail -BG "$1" | tail -n 1 | tr -dc 0-9; }
tmp=${TMPDIR:-/tmp}
if [ "$(df --output=target . | tail -n 1)" = "$(df --output=target "$tmp" | tail -n 1)" ]; then
  need=( ". 8" )
else
  need=( ". 6" "$tmp 2" )
fi
for pair in "${need[@]}"; do
  read -r dir gb <<<"$pair"
  if [ "$(free_gb "$dir")" -lt "$gb" ]; then
    echo "scripts/test.sh: $(free_gb "$dir") GB free under $(cd "$dir" && pwd); the run needs about $gb GB there" >&2
    exit 1
  fi
done

bash scripts/setup.sh test

jobs=$(nproc)
serial=${CLICKER_TEST_SERIAL:-0}
mkdir -p build-logs
# A failing stage ends the script: stop what still builds behind it.
trap 'kill $(jobs -p) 2>/dev/null || true' EXIT

# Runs "$@" at nice 19 in the background, its output in build-logs/$1.log;
# `finish NAME` waits for it and fails with the log's tail if it failed.
declare -A background=()
behind() {
  local name=$1
  shift
  if [ "$serial" = 1 ]; then
    "$@"
    return
  fi
  nice -n 19 "$@" >"build-logs/$name.log" 2>&1 &
  background[$name]=$!
}
finish() {
  local name=$1
  [ -n "${background[$name]:-}" ] || return 0
  if ! wait "${background[$name]}"; then
    echo "== $name failed:"
    tail -n 60 "build-logs/$name.log"
    return 1
  fi
  echo "== $name done (build-logs/$name.log)"
}

echo "== Release build: unit, integration and browser tests"
cmake --preset release >/dev/null
cmake --build --preset release -j "$jobs"

echo "== ASan + UBSan build (in the background, nice 19)"
behind asan-build bash -c "cmake --preset asan-ubsan >/dev/null && cmake --build --preset asan-ubsan -j $jobs"

ctest --preset release -j "$jobs" --label-exclude bench
finish asan-build

echo "== ASan + UBSan tests: unit and integration"
# The fuzz targets build meanwhile (clang, nice 19): scripts/fuzz.sh --build-only.
behind fuzz-build bash scripts/fuzz.sh --build-only
# The preset leaves out the browser tests and the three 200-participant
# simulations: they ran on the Release build, and the smaller simulations
# cover the same code here. It compiles at -O0: the sanitizer build was most
# of CI's time.
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --preset asan-ubsan -j "$jobs"
finish fuzz-build

echo "== Fuzzing: each libFuzzer target for ${CLICKER_FUZZ_SECONDS:-20} s (scripts/fuzz.sh runs them longer)"
bash scripts/fuzz.sh "${CLICKER_FUZZ_SECONDS:-20}"
