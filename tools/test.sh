#!/usr/bin/env bash
# The whole test suite: installs what is missing, builds, runs every test (GUI and OpenGL tests under
# Xvfb with Mesa), then the core, io and widget tests again under AddressSanitizer + UndefinedBehaviorSanitizer
# and the widget and suit tests (file loading, background analysis, edits during it, the suit's acquisition
# thread and session) under ThreadSanitizer.
# The sanitizer builds make only the test programs they run. The OpenGL tests (Gl*) run in the default
# build only: under the sanitizers Mesa's llvmpipe threads are not instrumented and the full unwinder
# deadlocks in them (tests/CMakeLists.txt), and they touch no thread of ours.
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
xvfb-run -a -s "-screen 0 1600x1000x24 -noreset" ctest --test-dir build/default --output-on-failure -j 2 --timeout 600

echo "== build (preset asan: core, io and widget tests under ASan+UBSan)"
bash tools/build.sh asan kinema_core_tests kinema_io_tests kinema_suit_tests kinema_ui_tests \
  kinema_fuzz_seeds_cset kinema_fuzz_seeds_norms kinema_fuzz_seeds_mapping
echo "== tests under ASan+UBSan (suppressions for uninstrumented libraries: tests/lsan.supp)"
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build/asan --output-on-failure -j 2 -L '^(core|io|suit|ui)$' --timeout 900

echo "== build (preset tsan: widget tests under ThreadSanitizer)"
bash tools/build.sh tsan kinema_suit_tests kinema_ui_tests
echo "== tests under ThreadSanitizer (suppressions, each with its reason: tests/tsan.supp)"
# halt_on_error: the first report fails the test at once; without it a report still fails it (exit 66).
TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1 \
  ctest --test-dir build/tsan --output-on-failure -j 2 -L '^(suit|ui)$' --timeout 900
