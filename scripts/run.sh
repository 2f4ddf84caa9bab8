#!/usr/bin/env bash
# The run command: set up, build (Release) and start `clicker serve` on the
# default study with an SQLite file under data/. Extra arguments go to
# `clicker serve` (e.g. --listen 0.0.0.0:8080).
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/setup.sh run
cmake --preset release >/dev/null
cmake --build --preset release --target clicker
mkdir -p data
exec build/bin/clicker serve --db data/clicker.sqlite "$@"
