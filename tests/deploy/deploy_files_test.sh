#!/usr/bin/env bash
# deploy/'s systemd units and compose file, checked as far as this machine
# can: systemd-analyze verify (an unknown or misspelt directive fails), the
# services' exposure score, the variables the units read against
# clicker.env.example, its serve options against `clicker serve --help`,
# and compose.yaml's structure.
# Usage: deploy_files_test.sh SOURCE_DIR CLICKER_BINARY
set -euo pipefail
src="$1"
clicker="$2"
deploy="$src/deploy"
tmp="$(mktemp -d /tmp/clicker-deploy-files-XXXXXX)"
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

# 1. The units, as systemd reads them, in a root holding the system's own units.
if command -v systemd-analyze >/dev/null 2>&1 && [ -d /lib/systemd/system ]; then
  mkdir -p "$tmp/root/usr/local/bin" "$tmp/root/etc/systemd/system" "$tmp/root/usr/lib/systemd"
  # verify resolves paths inside the root: a stand-in executable where the units expect clicker.
  printf '#!/bin/sh\n' >"$tmp/root/usr/local/bin/clicker"
  chmod +x "$tmp/root/usr/local/bin/clicker"
  ln -s /lib/systemd/system "$tmp/root/usr/lib/systemd/system"
  cp "$deploy/clicker@.service" "$deploy/clicker-backup@.service" "$deploy/clicker-backup@.timer" "$tmp/root/etc/systemd/system/"
  out=$(systemd-analyze --root="$tmp/root" verify clicker@study.service clicker-backup@study.service \
        clicker-backup@study.timer 2>&1) || fail "systemd-analyze verify: $out"
  [ -z "$out" ] || fail "systemd-analyze verify complains: $out"
  for unit in clicker@study.service clicker-backup@study.service; do
    level=$(systemd-analyze --offline=true --root="$tmp/root" security "$unit" 2>/dev/null \
            | sed -n 's/.*Overall exposure level for [^:]*: \([0-9.]*\).*/\1/p')
    [ -n "$level" ] || fail "no exposure level for $unit"
    /usr/bin/python3 -c "import sys; sys.exit(0 if float('$level') <= 2.5 else 1)" \
      || fail "$unit is exposed at $level (more than 2.5): a hardening option went missing"
    echo "$unit: exposure $level"
  done
else
  echo "systemd-analyze not here: units not verified"
fi

# 2. Every variable the units expand is set by the example environment file.
for var in $(grep -ho '\${\?CLICKER_[A-Z_]*' "$deploy/clicker@.service" "$deploy/clicker-backup@.service" | tr -d '${' | sort -u); do
  grep -q "^$var=" "$deploy/clicker.env.example" || fail "clicker.env.example does not set $var"
done
help=$("$clicker" serve --help)
options=$(sed -n 's/^CLICKER_SERVE_OPTIONS=//p' "$deploy/clicker.env.example")
for word in $options; do
  case "$word" in
    --*) grep -q -- "$word" <<<"$help" || fail "clicker serve has no option $word (clicker.env.example)";;
  esac
done

# 3. compose.yaml: the services, the Dockerfile and the Caddyfile it names.
/usr/bin/python3 - "$deploy" <<'PY'
import os, sys, yaml
deploy = sys.argv[1]
compose = yaml.safe_load(open(os.path.join(deploy, "compose.yaml")))
services = compose["services"]
assert set(services) == {"clicker", "caddy"}, services
build = services["clicker"]["build"]
assert os.path.isfile(os.path.join(deploy, build["context"], build["dockerfile"])), build
assert any(v.startswith("clicker-data:/var/lib/clicker") for v in services["clicker"]["volumes"])
caddyfile = [v.split(":")[0] for v in services["caddy"]["volumes"] if v.endswith("/etc/caddy/Caddyfile:ro")]
assert caddyfile and os.path.isfile(os.path.join(deploy, caddyfile[0])), caddyfile
assert services["caddy"]["depends_on"]["clicker"]["condition"] == "service_healthy"
for name in ("clicker-data", "clicker-backups", "caddy-data", "caddy-config"):
    assert name in compose["volumes"], name
PY
echo "deploy files: ok"
