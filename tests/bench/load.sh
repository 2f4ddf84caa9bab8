#!/usr/bin/env bash
# tests/bench/load.sh N [RATE]: N simulated participants of need-for-speed,
# arriving at RATE per second (default 50), against a Release `clicker serve`
# with a fresh database on this machine, with quick pages and long blocks so
# that nearly all of them train at once. Samples the server's CPU and RSS and
# its /metrics once a second and prints one row of docs/PERFORMANCE.md's table
# (figures while at least 90% of the peak of live sessions ran), the pages'
# own lateness and HTTP latency, and the machine's load before and after.
# Environment: LOAD_STEPS (steps a trainer gives a training block before it
# presses Finish, default 200), LOAD_SECONDS (stop the load generator after
# this long, once the plateau was seen; default: let every participant
# finish), LOAD_SEED (default 1), LOAD_NICE (the load generator's
# niceness, default 0: 10 lets the server have the cores first, as it would
# with its clients on other machines), KEEP=1 keeps the work
# folder (database, samples, logs). Needs build/bin/clicker (cmake --preset
# release && cmake --build build --target clicker) and curl.
set -euo pipefail
cd "$(dirname "$0")/../.."

n=${1:?usage: tests/bench/load.sh N [RATE]}
rate=${2:-50}
steps=${LOAD_STEPS:-200}
seed=${LOAD_SEED:-1}
bin=build/bin/clicker
[ -x "$bin" ] || { echo "load.sh: no $bin; build it: cmake --preset release && cmake --build build --target clicker" >&2; exit 2; }
command -v curl >/dev/null || { echo "load.sh: needs curl" >&2; exit 2; }

work=$(mktemp -d /tmp/clicker-load.XXXXXX)
server_pid=""
sampler_pid=""
cleanup() {
  [ -n "$sampler_pid" ] && kill "$sampler_pid" 2>/dev/null || true
  [ -n "$server_pid" ] && kill "$server_pid" 2>/dev/null && wait "$server_pid" 2>/dev/null || true
  [ "${KEEP:-0}" = 1 ] && echo "load.sh: kept $work" >&2 || rm -rf "$work"
}
trap cleanup EXIT

# Each participant holds a few descriptors in the load generator and in the server.
ulimit -n "$(ulimit -Hn)"

free_port() { python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'; }
port=$(free_port)
metrics_port=$(free_port)
export CLICKER_RESEARCHER_PASSWORD="load-test-password-$$"
echo "$CLICKER_RESEARCHER_PASSWORD" | "$bin" admin add-user load --db "$work/load.sqlite" >/dev/null

printf '{"patience_steps": %d, "finish_after_goal_steps": %d, "page_seconds": [0.5, 1.0]}\n' "$steps" "$steps" \
  >"$work/trainers.json"

load_before=$(cut -d' ' -f1-3 /proc/loadavg)
# All CPUs' time (jiffies) and the part the hypervisor gave to others
# (steal): a run whose neighbours took the cores says so.
cpu_times() { awk '$1 == "cpu" { total = 0; for (i = 2; i <= 9; i++) total += $i; print total, $9 }' /proc/stat; }
read -r cpu_total_before steal_before < <(cpu_times)
"$bin" serve --study studies/need-for-speed --db "$work/load.sqlite" --listen "127.0.0.1:$port" \
  --metrics-listen "127.0.0.1:$metrics_port" --starts-per-address 1000000 >"$work/serve.log" 2>&1 &
server_pid=$!
for _ in $(seq 100); do
  curl -sf "http://127.0.0.1:$port/healthz" >/dev/null && break
  sleep 0.1
done

# One line a second: time, server CPU ticks (user+system), RSS KiB, live
# sessions, writer queue now and its peak.
ticks=$(getconf CLK_TCK)
sample() {
  while kill -0 "$server_pid" 2>/dev/null; do
    local cpu rss m
    cpu=$(awk '{print $14 + $15}' "/proc/$server_pid/stat")
    rss=$(awk '/^VmRSS/ {print $2}' "/proc/$server_pid/status")
    m=$(curl -sf "http://127.0.0.1:$metrics_port/metrics" || true)
    printf '%s %s %s %s %s %s\n' "$(date +%s.%N)" "$cpu" "$rss" \
      "$(awk '/^clicker_live_sessions / {print $2}' <<<"$m")" \
      "$(awk '/^clicker_writer_queue_jobs / {print $2}' <<<"$m")" \
      "$(awk '/^clicker_writer_queue_jobs_max / {print $2}' <<<"$m")"
    sleep 1
  done
}
sample >"$work/samples.txt" &
sampler_pid=$!

nice -n "${LOAD_NICE:-0}" "$bin" simulate --study studies/need-for-speed --participants "$n" --rate "$rate" --seed "$seed" \
  --trainers "$work/trainers.json" --connect "ws://127.0.0.1:$port" --researcher load --quiet >"$work/simulate.txt" 2>&1 &
simulate_pid=$!
if [ -n "${LOAD_SECONDS:-}" ]; then
  ( sleep "$LOAD_SECONDS"; touch "$work/stopped"; kill "$simulate_pid" 2>/dev/null ) &
fi
status=0
wait "$simulate_pid" || status=$?
# The server's own figures since it started (a fresh server: this run's).
metrics=$(curl -sf "http://127.0.0.1:$metrics_port/metrics")
kill "$sampler_pid" 2>/dev/null || true
sampler_pid=""
load_after=$(cut -d' ' -f1-3 /proc/loadavg)
read -r cpu_total_after steal_after < <(cpu_times)

if [ -e "$work/stopped" ]; then
  echo "load generator stopped after $LOAD_SECONDS s (LOAD_SECONDS); the figures below are the server's until then"
else
  cat "$work/simulate.txt"
  [ "$status" = 0 ] || echo "load.sh: the load generator exited with $status (failures above)"
fi
echo
echo "| participants | peak live sessions | server cores (≥ 90% of peak) | steps sent | send lateness p50 / p99 / p99.9 / max | RSS per live session | writer queue max |"
echo "|---|---|---|---|---|---|---|"
ms() { awk -v m="$1" '$1 == m {printf "%.3f ms", $2 * 1000}' <<<"$metrics"; }
lateness="$(ms 'clicker_step_lateness_quantile_seconds{quantile="0.5"}') / $(ms 'clicker_step_lateness_quantile_seconds{quantile="0.99"}') / $(ms 'clicker_step_lateness_quantile_seconds{quantile="0.999"}') / $(ms clicker_step_lateness_max_seconds)"
steps=$(awk '$1 == "clicker_step_lateness_seconds_count" {print $2}' <<<"$metrics")
awk -v n="$n" -v ticks="$ticks" -v lateness="$lateness" -v steps="$steps" '
  NF >= 6 && $4 != "" { t[NR] = $1; cpu[NR] = $2; rss[NR] = $3; live[NR] = $4; qmax = ($6 > qmax ? $6 : qmax)
                        if ($4 > peak) { peak = $4 } if (first == 0) { first = NR; rss0 = $3 } last = NR }
  END {
    for (i = first; i <= last; i++) if (live[i] >= 0.9 * peak) { if (!a) a = i; b = i; if (rss[i] > rssmax) { rssmax = rss[i]; at = live[i] } }
    cores = (b > a) ? (cpu[b] - cpu[a]) / ticks / (t[b] - t[a]) : 0
    per = (at > 0) ? (rssmax - rss0) / at : 0
    printf "| %d | %d | %.2f | %d | %s | %.0f KiB | %d |\n", n, peak, cores, steps, lateness, per, qmax
  }' "$work/samples.txt"
echo
steal=$(awk -v t=$((cpu_total_after - cpu_total_before)) -v s=$((steal_after - steal_before)) \
  'BEGIN { printf "%.1f", (t > 0) ? 100 * s / t : 0 }')
echo "machine load (1, 5, 15 min) before: $load_before; after: $load_after; $(nproc) cores; CPU stolen by the hypervisor during the run: $steal%"
