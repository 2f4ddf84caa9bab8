#!/usr/bin/env bash
# The container image's recipe without a container engine: runs the build
# step deploy/Dockerfile runs (deploy/image.sh build, into a staging root),
# checks that the runtime package list is exactly what the binary links
# (deploy/image.sh check), then starts the staged binary with the
# Dockerfile's own ENTRYPOINT + CMD (paths mapped into the staging root) and
# probes it with the Dockerfile's own HEALTHCHECK command.
# Usage: image_recipe_test.sh SOURCE_DIR BUILD_DIR
set -euo pipefail
src="$1"
build="$2"
tmp="$(mktemp -d /tmp/clicker-image-recipe-XXXXXX)"
server_pid=""
cleanup() {
  if [ -n "$server_pid" ]; then kill -TERM "$server_pid" 2>/dev/null || true; wait "$server_pid" 2>/dev/null || true; fi
  rm -rf "$tmp"
}
trap cleanup EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

# The Dockerfile's steps and commands, as JSON arrays, one per line:
# ENTRYPOINT + CMD, then the HEALTHCHECK command.
/usr/bin/python3 - "$src/deploy/Dockerfile" >"$tmp/commands" <<'PY'
import json, re, sys
text = open(sys.argv[1]).read().replace("\\\n", " ")
lines = [l.strip() for l in text.splitlines() if l.strip() and not l.lstrip().startswith("#")]
def one(prefix):
    found = [l[len(prefix):].strip() for l in lines if l.startswith(prefix)]
    if len(found) != 1:
        sys.exit(f"expected one {prefix.strip()} line, found {len(found)}")
    return found[0]
runs = [l for l in lines if l.startswith("RUN ")]
assert any(r == "RUN deploy/image.sh build /stage" for r in runs), runs
assert any(r.startswith("RUN /tmp/image/image.sh runtime") for r in runs), runs
assert "COPY --from=build /stage/ /" in lines, "the runtime stage copies the staging root"
assert one("USER ") == "clicker"
health = one("HEALTHCHECK ")
cmd = json.loads(health[health.index("CMD ") + 4:])
print(json.dumps(json.loads(one("ENTRYPOINT ")) + json.loads(one("CMD "))))
print(json.dumps(cmd))
PY

"$src/deploy/image.sh" build "$tmp/stage" "$build"
"$src/deploy/image.sh" check "$tmp/stage"
[ -x "$tmp/stage/usr/local/bin/clicker" ] || fail "no staged binary"
[ -f "$tmp/stage/usr/local/share/clicker/web/index.html" ] || fail "no staged web/"
[ -f "$tmp/stage/usr/local/share/clicker/web/node_modules/uplot/dist/uPlot.esm.js" ] || fail "no staged uPlot"
outside=$(cd "$tmp/stage" && find . -mindepth 1 -maxdepth 2 ! -path ./usr ! -path ./usr/local)
[ -z "$outside" ] || fail "the stage installs outside /usr/local: $outside"

# Paths of the image mapped into the staging root; the port picked freely.
map() {
  /usr/bin/python3 -c '
import json, sys
stage, data, port = sys.argv[1:4]
for word in json.loads(sys.stdin.read()):
    word = word.replace("/usr/local", stage + "/usr/local").replace("/var/lib/clicker", data)
    word = word.replace("0.0.0.0:8080", "127.0.0.1:0").replace("127.0.0.1:8080", "127.0.0.1:" + port)
    print(word)' "$tmp/stage" "$tmp/data" "${1:-0}"
}
mkdir -p "$tmp/data"
mapfile -t serve < <(sed -n 1p "$tmp/commands" | map)
(cd "$tmp/data" && exec "${serve[@]}") >"$tmp/serve.log" 2>&1 &
server_pid=$!
port=""
for _ in $(seq 1 300); do
  port=$(sed -n 's#^listening on http://127.0.0.1:\([0-9]*\)/$#\1#p' "$tmp/serve.log")
  [ -n "$port" ] && break
  kill -0 "$server_pid" 2>/dev/null || { cat "$tmp/serve.log" >&2; fail "the image's command did not start"; }
  sleep 0.1
done
[ -n "$port" ] || { cat "$tmp/serve.log" >&2; fail "the image's command did not listen"; }
grep -q "database: *$tmp/data/clicker.sqlite" "$tmp/serve.log" || { cat "$tmp/serve.log" >&2; fail "not the volume's database"; }

mapfile -t health < <(sed -n 2p "$tmp/commands" | map "$port")
"${health[@]}" | tee "$tmp/health.log"
grep -q "HTTP 200, status ok" "$tmp/health.log" || fail "the HEALTHCHECK command did not report ok"
# A stopped server fails the health check.
kill -TERM "$server_pid"
wait "$server_pid" || fail "the server did not stop cleanly"
server_pid=""
if "${health[@]}" >/dev/null; then fail "the HEALTHCHECK passed with no server"; fi
"$tmp/stage/usr/local/bin/clicker" check "$tmp/stage/usr/local/share/clicker/studies/need-for-speed" >/dev/null \
  || fail "the staged default study does not check"
echo "image recipe: ok"
