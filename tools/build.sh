#!/usr/bin/env bash
# Configures and builds a CMake preset: tools/build.sh PRESET [TARGET...]
# KINEMA_JOBS sets the number of parallel jobs (default: one per core).
set -euo pipefail
cd "$(dirname "$0")/.."
preset=$1; shift
dir=build/$preset
# Configuring again is cheap and picks up changed presets.
cmake --preset "$preset" >/dev/null
jobs=${KINEMA_JOBS:-$(nproc)}
if [ $# -gt 0 ]; then
  cmake --build "$dir" -j "$jobs" --target "$@"
else
  cmake --build "$dir" -j "$jobs"
fi
