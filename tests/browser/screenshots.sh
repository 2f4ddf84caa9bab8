#!/bin/sh
# Screenshots of every page of each shipped study at 1280x720, for the study
# READMEs: studies/<name>/screenshots/*.jpg and index.md (tests/browser/screenshots.js).
# A tool, not a test. Usage: tests/browser/screenshots.sh [build/bin/clicker] [--picture] [study ...]
# (--picture: only need-for-speed's images/training_screen.png, the instructions' picture)
# (default: need-for-speed learning-from-nothing action-assignment; about 20 minutes,
# most of it action-assignment's two 200-step blocks at 2 s a step).
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
binary=$root/build/bin/clicker
case ${1:-} in
  ''|--*) ;;
  *) if [ -f "$1" ]; then binary=$1; shift; fi ;;
esac
[ -x "$binary" ] || { echo "no clicker binary at $binary (build it first, or pass its path)" >&2; exit 2; }
[ -d "$here/node_modules/playwright-core" ] || { echo "run scripts/setup.sh test first (playwright-core)" >&2; exit 2; }
CLICKER_BINARY=$binary CLICKER_SOURCE_DIR=$root exec node "$here/screenshots.js" "$@"
