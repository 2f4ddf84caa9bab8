#!/usr/bin/env bash
# Installs what Clicker needs on Debian 12, skipping what is already there, so
# it is safe to run again. Usage: scripts/setup.sh [run|test]
#   run:  what building and serving needs
#   test: that plus the test tools (GoogleTest, Google Benchmark, Chromium,
#         Node.js and the browser-test packages from npm)
set -euo pipefail
cd "$(dirname "$0")/.."

mode=${1:-run}
packages=(g++ cmake ninja-build pkgconf libboost1.81-dev nlohmann-json3-dev libsqlite3-dev libsqlitecpp-dev libsodium-dev
          libeigen3-dev libspdlog-dev libjemalloc-dev zlib1g-dev sqlite3)
if [ "$mode" = test ]; then
  # clang and its runtime libraries: the libFuzzer targets (scripts/fuzz.sh).
  # python3-jsonschema, python3-yaml: tests/schema and tests/deploy.
  packages+=(libgtest-dev libbenchmark-dev chromium clang libclang-rt-14-dev python3-jsonschema python3-yaml)
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# Node.js may come from Debian or elsewhere: only install it if there is none.
# Both modes need npm: web/ installs the dashboard's plotting library.
if ! command -v npm >/dev/null 2>&1; then
  missing+=(nodejs npm)
fi

if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# The researcher dashboard's plotting library (uPlot), pinned by
# web/package-lock.json and served by clicker from web/node_modules (no CDN).
if [ ! -d web/node_modules/uplot ] || [ web/package-lock.json -nt web/node_modules/.package-lock.json ]; then
  (cd web && npm ci --no-audit --no-fund --loglevel=error)
fi

if [ "$mode" = test ]; then
  # The lock file pins playwright-core; it never downloads a browser.
  if [ ! -d tests/browser/node_modules/playwright-core ] || \
     [ tests/browser/package-lock.json -nt tests/browser/node_modules/.package-lock.json ]; then
    (cd tests/browser && PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1 npm ci --no-audit --no-fund --loglevel=error)
  fi
fi
