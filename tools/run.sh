#!/usr/bin/env bash
# Runs Kinema's main job: installs what is missing, builds, and opens the desktop program on the
# built-in demo (or on FILE.bvh when given). Without a display it says so and does the headless
# equivalent: bakes the demo (or reads FILE) and prints its summary and deviation analysis.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh
export CCACHE_DIR=${CCACHE_DIR:-$HOME/.cache/kinema-ccache}
# Paths relative to the clone, so a fresh clone in another folder reuses the cache.
export CCACHE_BASEDIR=$PWD CCACHE_NOHASHDIR=1
bash tools/build.sh default kinema
kinema=build/default/app/kinema
if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
  exec "$kinema" "$@"
fi
echo "kinema: no display here (DISPLAY is not set): running the headless equivalent."
file=${1:-}
if [ -z "$file" ]; then
  file=build/default/demo-normal.bvh
  "$kinema" demo normal -o "$file"
fi
"$kinema" info "$file"
if "$kinema" analyze --help >/dev/null 2>&1; then
  "$kinema" analyze "$file" --norms aaos
fi
