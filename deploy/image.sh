#!/usr/bin/env bash
# The container image's build steps. deploy/Dockerfile runs them, and
# tests/deploy/image_recipe_test.sh runs them on every CI run, so the recipe
# cannot rot on a machine without a container engine.
#
#   deploy/image.sh build STAGE [BUILD_DIR]
#       Build the Release `clicker` and install it, web/ and studies/ under
#       STAGE/usr/local (the runtime image copies STAGE/ to /). Without
#       BUILD_DIR: set up (scripts/setup.sh run) and configure the release
#       preset; with it: an already configured tree (the test's own).
#   deploy/image.sh runtime
#       In the runtime image, as root: install only the libraries clicker
#       links (deploy/runtime-packages.txt), create the `clicker` user, its
#       data folder /var/lib/clicker and backup folder /var/backups/clicker.
#   deploy/image.sh check STAGE
#       Every shared library STAGE/usr/local/bin/clicker loads comes from a
#       package in deploy/runtime-packages.txt, and the list has no other.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
packages_file="$here/runtime-packages.txt"

runtime_packages() {
  [ -f "$packages_file" ] || { echo "image.sh: no $packages_file" >&2; exit 1; }
  grep -v -e '^\s*#' -e '^\s*$' "$packages_file"
}

case "${1:-}" in
  build)
    stage="${2:?usage: deploy/image.sh build STAGE [BUILD_DIR]}"
    build="${3:-}"
    cd "$here/.."
    if [ -z "$build" ]; then
      bash scripts/setup.sh run
      cmake --preset release >/dev/null
      build=build
    fi
    cmake --build "$build" --target clicker
    DESTDIR="$stage" cmake --install "$build" --prefix /usr/local >/dev/null
    echo "image.sh: staged $(du -sh "$stage" | cut -f1) under $stage"
    ;;
  runtime)
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq
    # shellcheck disable=SC2046
    apt-get install -y -qq --no-install-recommends $(runtime_packages)
    rm -rf /var/lib/apt/lists/*
    # A fixed uid, so a volume's files keep their owner across image rebuilds.
    useradd --system --uid 10001 --user-group --home-dir /var/lib/clicker --shell /usr/sbin/nologin clicker
    install -d -o clicker -g clicker -m 0750 /var/lib/clicker /var/backups/clicker
    ;;
  check)
    stage="${2:?usage: deploy/image.sh check STAGE}"
    binary="$stage/usr/local/bin/clicker"
    needed=$(ldd "$binary" | awk '/=>/ { print $3 } /^\s*\/lib/ { print $1 }' | sort -u | while read -r lib; do
      [ -n "$lib" ] || continue
      # Debian 12 merged /lib into /usr/lib; dpkg knows each file by one of the two names.
      pkg=$(dpkg -S "$lib" 2>/dev/null || dpkg -S "$(realpath "$lib")" 2>/dev/null || dpkg -S "${lib#/usr}" 2>/dev/null || true)
      [ -n "$pkg" ] || { echo "image.sh: no Debian package ships $lib" >&2; exit 1; }
      echo "${pkg%%:*}"
    done | sort -u)
    listed=$(runtime_packages | sort -u)
    if [ "$needed" != "$listed" ]; then
      echo "image.sh: deploy/runtime-packages.txt does not match what clicker links" >&2
      diff <(echo "$listed") <(echo "$needed") | sed 's/^< /  listed, not needed: /; s/^> /  needed, not listed: /' | grep '^  ' >&2
      exit 1
    fi
    echo "image.sh: clicker links only libraries of deploy/runtime-packages.txt ($(echo "$listed" | wc -l) packages)"
    ;;
  *)
    sed -n '2,20p' "$0" | sed 's/^# \{0,1\}//'
    exit 2
    ;;
esac
