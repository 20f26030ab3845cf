#!/bin/sh
# The install test (CTest label "install", default build only): installs Kinema into a temporary prefix with
# `cmake --install`, moves that prefix elsewhere (the install must be relocatable), hides the source and
# build trees, and runs the installed program as a user would: --version (names the installed data), info,
# demo, analyze against every built-in norm set, norms, and the desktop program for one frame (under
# Xvfb when there is no display). It also checks the installed files: data, guide, docs, man page (every
# command), desktop entry, metainfo, MIME types and icons, and validates them when the validators exist.
#
# Hiding the trees: the build tree cannot be moved aside while CTest runs other tests in it, so the
# program runs in a private mount namespace (unshare --mount) where an empty read-only tmpfs lies over the
# source tree and over the build tree; nothing outside this process sees it. Without unshare (not root,
# no CAP_SYS_ADMIN) the program runs beside the trees and the test relies on --version naming the moved
# prefix's data (an installed program never reads the source tree: io/ResourcePaths.h); it says so.
#
# Usage: install-test.sh CMAKE BUILD_DIR SOURCE_DIR
set -eu
cmake=$1
build=$(cd "$2" && pwd)
source=$(cd "$3" && pwd)
tmp=$(mktemp -d /tmp/kinema-install-test.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "install test: FAILED: $*" >&2; exit 1; }

echo "== cmake --install into $tmp/prefix"
"$cmake" --install "$build" --prefix "$tmp/prefix" >"$tmp/install.log" || { cat "$tmp/install.log"; fail "cmake --install"; }
mv "$tmp/prefix" "$tmp/moved"
prefix=$tmp/moved
id=io.github.kinema.Kinema

echo "== installed files"
for f in bin/kinema share/kinema/norms/aaos.json share/kinema/demos/normal.cset share/kinema/gait/schwartz2008.json \
         share/kinema/guide/README.md share/kinema/guide/docs/gait.md share/kinema/guide/docs/images/demo-start.png \
         share/doc/kinema/README.md share/doc/kinema/copyright share/doc/kinema/changelog.gz \
         share/man/man1/kinema.1.gz share/applications/$id.desktop share/metainfo/$id.metainfo.xml \
         share/mime/packages/$id.xml share/icons/hicolor/scalable/apps/$id.svg lib/udev/rules.d/70-kinema-suit.rules; do
  [ -s "$prefix/$f" ] || fail "$f is not installed"
done
for size in 16 22 24 32 48 64 128 256 512; do
  [ -s "$prefix/share/icons/hicolor/${size}x${size}/apps/$id.png" ] || fail "the ${size}x${size} icon is not installed"
done
# The compiled translations: each .qm file the build made is installed.
find "$build" -name '*.qm' -not -path '*/_CPack_Packages/*' > "$tmp/qm.txt"
while read -r qm; do
  [ -s "$prefix/share/kinema/translations/$(basename "$qm")" ] || fail "translation $(basename "$qm") is not installed"
done < "$tmp/qm.txt"

# Everything below runs the moved copy with no override and, where possible, with both trees hidden.
cd "$tmp"
run_hidden() {
  if [ "${KINEMA_INSTALL_TEST_HIDDEN:-}" = 1 ]; then "$@"; return; fi
  if unshare --mount true 2>/dev/null; then
    KINEMA_INSTALL_TEST_HIDDEN=1 unshare --mount sh -c '
      # The build tree first: when it lies inside the source tree, the second mount hides both.
      for d in "$1" "$0"; do mount -t tmpfs -o ro,size=64k kinema-hidden "$d" || exit 97; done
      shift; exec "$@"' "$source" "$build" "$@"
  else
    "$@"
  fi
}
if unshare --mount true 2>/dev/null; then
  run_hidden sh -c "[ ! -e '$source/CMakeLists.txt' ] && [ ! -e '$build/CMakeCache.txt' ]" || fail "the trees could not be hidden"
  echo "(source and build trees hidden in a private mount namespace)"
else
  echo "(unshare --mount is not permitted here: the trees stay visible; --version must still name the moved prefix)"
fi
kinema() { run_hidden env -u KINEMA_RESOURCE_DIR -u KINEMA_NORMS_DIR -u KINEMA_DEMOS_DIR -u KINEMA_GAIT_DIR \
  "$prefix/bin/kinema" "$@"; }

echo "== kinema --version"
kinema --version | tee version.txt
grep -qx "Resources: $prefix/share/kinema (installed)" version.txt || fail "the installed program does not read its data from $prefix/share/kinema"

echo "== kinema demo, info, analyze (every built-in norm set), gait"
kinema demo --list
kinema demo normal -o normal.bvh
kinema info normal.bvh
ids=$(kinema norms --list | awk '{print $1}')
[ -n "$ids" ] || fail "kinema norms --list names no norm set"
for n in $ids; do
  echo "-- analyze --norms $n"
  kinema analyze normal.bvh --norms "$n" > "analyze-$n.txt" || fail "kinema analyze --norms $n"
  [ -s "analyze-$n.txt" ] || fail "kinema analyze --norms $n printed nothing"
done
head -n 5 analyze-aaos.txt
kinema gait normal.bvh > gait.txt || fail "kinema gait"

echo "== the man page lists every command"
commands=$(kinema --help | awk '/^Subcommands:/ {on = 1; next} on && /^  [a-z]/ {print $1} on && /^[^ ]/ {on = 0}')
[ -n "$commands" ] || fail "kinema --help lists no command"
gzip -dc "$prefix/share/man/man1/kinema.1.gz" > kinema.1
for c in $commands; do grep -q "^\.SS \"kinema $c\"" kinema.1 || fail "the man page does not describe kinema $c"; done

echo "== the desktop program, one frame"
gui() {
  if [ -n "${DISPLAY:-}" ]; then kinema "$@"
  elif command -v xvfb-run >/dev/null; then run_hidden xvfb-run -a -s "-screen 0 1600x1000x24 -noreset" env -u KINEMA_RESOURCE_DIR \
    "$prefix/bin/kinema" "$@"
  else fail "no display and no xvfb-run for the desktop program"; fi
}
gui --screenshot first-frame.png normal.bvh | tee gui.txt
grep -q "^kinema: first frame of normal.bvh" gui.txt || fail "the desktop program did not show normal.bvh"
[ "$(head -c 8 first-frame.png | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ] || fail "the screenshot is not a PNG"
gui --screenshot demo.png > gui-demo.txt
grep -q "^kinema: first frame of Demo" gui-demo.txt || fail "the desktop program did not open its demo"

echo "== validators"
if command -v desktop-file-validate >/dev/null; then desktop-file-validate "$prefix/share/applications/$id.desktop"; fi
if command -v appstreamcli >/dev/null; then appstreamcli validate --no-net "$prefix/share/metainfo/$id.metainfo.xml"; fi
if command -v xmllint >/dev/null; then xmllint --noout "$prefix/share/mime/packages/$id.xml"; fi
echo "install test: passed"
