#!/usr/bin/env bash
# Installs Clicker on a Debian 12 VPS: builds it, installs the binary, the web
# front end and the shipped studies, creates the `clicker` user and its data
# folder, and installs the systemd unit. Run from a clone, as root:
#   deploy/install.sh && systemctl enable --now clicker
# Then put deploy/Caddyfile (with your domain) in /etc/caddy/Caddyfile and
# `apt-get install caddy` for HTTPS.
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/setup.sh run
cmake --preset release >/dev/null
cmake --build --preset release --target clicker
cmake --install build --prefix /usr/local

id clicker >/dev/null 2>&1 || useradd --system --home /var/lib/clicker --shell /usr/sbin/nologin clicker
install -d -o clicker -g clicker -m 0750 /var/lib/clicker
install -m 0644 deploy/clicker.service /etc/systemd/system/clicker.service
systemctl daemon-reload 2>/dev/null || true
echo "installed: /usr/local/bin/clicker, /usr/local/share/clicker/{web,studies}, /var/lib/clicker"
echo "start it:  systemctl enable --now clicker   (then: curl http://127.0.0.1:8080/healthz)"
