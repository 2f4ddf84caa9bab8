#!/usr/bin/env bash
# Installs Clicker on a Debian 12 VPS from a clone, as root:
#   deploy/install.sh [STUDY]        (default STUDY: need-for-speed)
# builds and installs the binary, the web front end and the shipped studies
# (/usr/local), creates the `clicker` user, its data and backup folders, the
# systemd units (one instance per study: clicker@STUDY, clicker-backup@STUDY)
# and /etc/clicker/STUDY.env when it does not exist yet. Safe to run again
# (an update: rebuild, reinstall, then `systemctl restart clicker@STUDY`).
# docs/OPERATIONS.md goes on from here (Caddy, backups, several studies).
set -euo pipefail
cd "$(dirname "$0")/.."
study="${1:-need-for-speed}"

bash scripts/setup.sh run
cmake --preset release >/dev/null
cmake --build --preset release --target clicker
cmake --install build --prefix /usr/local >/dev/null
install -d /usr/local/share/doc/clicker
install -m 0644 docs/OPERATIONS.md docs/RUNNING_A_STUDY.md /usr/local/share/doc/clicker/

id clicker >/dev/null 2>&1 || useradd --system --user-group --home-dir /var/lib/clicker --shell /usr/sbin/nologin clicker
install -d -o clicker -g clicker -m 0750 /var/lib/clicker /var/backups/clicker
install -d -m 0755 /etc/clicker
for unit in clicker@.service clicker-backup@.service clicker-backup@.timer; do
  install -m 0644 "deploy/$unit" "/etc/systemd/system/$unit"
done
env="/etc/clicker/$study.env"
if [ ! -e "$env" ]; then
  sed -e "s#studies/need-for-speed#studies/$study#; s#/need-for-speed#/$study#g" deploy/clicker.env.example >"$env"
  chgrp clicker "$env"
  chmod 0640 "$env"
  echo "wrote $env (check the port and the options)"
fi
systemctl daemon-reload 2>/dev/null || true
clicker check "/usr/local/share/clicker/studies/$study" >/dev/null || echo "warning: clicker check failed for $study"
echo "installed: /usr/local/bin/clicker, /usr/local/share/clicker/{web,studies}, /var/lib/clicker, /var/backups/clicker"
echo "start it:  systemctl enable --now clicker@$study clicker-backup@$study.timer"
echo "check it:  clicker health --url http://$(sed -n 's/^CLICKER_LISTEN=//p' "$env")/healthz"
