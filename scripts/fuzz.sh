#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz with Debian's clang
# (-fsanitize=fuzzer,address,undefined) and runs each from its seed corpus
# for SECONDS (default 300), as many at once as there are cores. New inputs
# that reach new code collect in build-fuzz/corpus/<target>/ (kept between
# runs); a crash, a sanitizer report or a failed property leaves its input in
# build-fuzz/findings/<target>/ and makes the script exit 1. scripts/test.sh
# runs it for a bounded time; docs/SECURITY.md records what it found.
# Usage: scripts/fuzz.sh [SECONDS] [TARGET...]   or   scripts/fuzz.sh --build-only
set -euo pipefail
cd "$(dirname "$0")/.."

build_only=0
if [ "${1:-}" = --build-only ]; then
  build_only=1
  shift
fi
seconds=${1:-300}
shift || true
all=(fuzz_client_message fuzz_query_string fuzz_cookie fuzz_static_path fuzz_rich_text fuzz_study)
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=("${all[@]}")

# A unity build, as the presets: the study loader library is ~40 server files.
cmake -S tests/fuzz -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_UNITY_BUILD=ON >/dev/null
cmake --build build-fuzz -j "$(nproc)" --target "${targets[@]}"
[ "$build_only" = 0 ] || exit 0

mkdir -p build-fuzz/logs
status=0
run() {
  local t=$1
  mkdir -p "build-fuzz/corpus/$t" "build-fuzz/findings/$t"
  # The first corpus folder receives new inputs; the seeds stay as committed.
  if "build-fuzz/bin/$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
      -artifact_prefix="build-fuzz/findings/$t/" "build-fuzz/corpus/$t" "tests/fuzz/corpus/$t" \
      >"build-fuzz/logs/$t.log" 2>&1; then
    echo "fuzz: $t: $(grep -m1 -o 'stat::number_of_executed_units: *[0-9]*' "build-fuzz/logs/$t.log" | grep -o '[0-9]*$') runs in ${seconds} s, no finding"
  else
    echo "fuzz: $t FOUND A PROBLEM: build-fuzz/findings/$t/ (log: build-fuzz/logs/$t.log)"
    grep -m5 -E 'ERROR|fuzz check failed|runtime error' "build-fuzz/logs/$t.log" || true
    return 1
  fi
}

jobs_max=$(nproc)
pids=()
for t in "${targets[@]}"; do
  while [ "$(jobs -rp | wc -l)" -ge "$jobs_max" ]; do
    wait -n || status=1
  done
  run "$t" &
  pids+=($!)
done
for p in "${pids[@]}"; do
  wait "$p" || status=1
done
exit $status
