#!/usr/bin/env bash
# One line: measure the trainer page's timing (docs/TIMING.md). $1: the clicker binary.
CLICKER_BINARY="$(realpath "${1:-build/bin/clicker}")" exec node "$(dirname "$0")/measure_timing.js" "${@:2}"
