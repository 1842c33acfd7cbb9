#!/usr/bin/env bash
# .ci/without-drawing-packages.sh CMD...: runs CMD as if the Debian -dev packages of render/ and plot/ were
# not installed: in a mount namespace of its own, their headers are gone from /usr/include (a copy without
# them is mounted there) and their pkg-config and CMake files are empty. The simulator-alone build runs
# under it, so an include or a find left unguarded fails the build instead of passing on a full machine.
# Needs root and mount namespaces (CI has both); elsewhere CMD runs as it is, with a note.
set -euo pipefail
PACKAGES=(libosmesa6-dev libegl-dev libgl-dev mesa-common-dev libavcodec-dev libavformat-dev libavutil-dev
          libswscale-dev libassimp-dev libfreetype-dev libfontconfig-dev libpng-dev libplplot-dev libxxhash-dev)

if [ "${1:-}" != "--inside" ]; then
  if [ "$(id -u)" -ne 0 ] || ! unshare -m true 2> /dev/null; then
    echo "without-drawing-packages: no mount namespace here (needs root): running with the packages present" >&2
    exec "$@"
  fi
  exec unshare -m --propagation private bash "$0" --inside "$@"
fi
shift

shadow=$(mktemp -d)
trap 'umount /usr/include 2> /dev/null || true; rm -rf "$shadow"' EXIT
cp -a /usr/include/. "$shadow/"
hidden=0
for p in "${PACKAGES[@]}"; do
  while read -r f; do
    case "$f" in
      /usr/include/*)
        if [ -f "$f" ] || [ -L "$f" ]; then rm -f "$shadow/${f#/usr/include/}"; hidden=$((hidden + 1)); fi ;;
      *.pc | */cmake/*)
        if [ -f "$f" ] && [ ! -L "$f" ]; then mount --bind /dev/null "$f"; hidden=$((hidden + 1)); fi ;;
    esac
  done < <(dpkg -L "$p" 2> /dev/null || true)
done
mount --bind "$shadow" /usr/include
echo "without-drawing-packages: ${#PACKAGES[@]} packages' ${hidden} headers, pkg-config and CMake files hidden" >&2
"$@"
