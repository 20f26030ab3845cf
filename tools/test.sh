#!/usr/bin/env bash
# The whole test suite: installs what is missing, builds, runs every test (GUI and OpenGL tests under
# Xvfb with Mesa), then the core and io tests again under AddressSanitizer + UndefinedBehaviorSanitizer.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh
export CCACHE_DIR=${CCACHE_DIR:-$HOME/.cache/kinema-ccache}
# Paths relative to the clone, so a fresh clone in another folder reuses the cache.
export CCACHE_BASEDIR=$PWD CCACHE_NOHASHDIR=1
export CCACHE_MAXSIZE=${CCACHE_MAXSIZE:-5G}

echo "== build (preset default)"
bash tools/build.sh default
echo "== tests"
xvfb-run -a -s "-screen 0 1600x1000x24" ctest --test-dir build/default --output-on-failure -j 2 --timeout 600

echo "== build (preset asan: core and io under ASan+UBSan)"
bash tools/build.sh asan
echo "== tests under ASan+UBSan"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build/asan --output-on-failure -j 2 -L 'core|io' --timeout 900
