#!/usr/bin/env bash
# Installs Kinema's Debian package on a clean Debian bookworm system and checks that it works there like a
# desktop application (issue 16; the results are in docs/install.md, "Tested on a clean bookworm system").
#
# Usage: tools/clean-install-test.sh [--keep] [--base DIR] [--shot PNG] DEB [ROOT]
#   DEB          the package, e.g. build/package/kinema_0.1.0_amd64.deb (tools/package.sh builds it)
#   ROOT         the folder for the clean system: it must not exist or be empty; a ROOT you name is kept,
#                a temporary one (under $TMPDIR or /var/tmp) is removed at the end unless --keep is given
#   --base DIR   copy the system from DIR (an untouched mmdebstrap result) instead of bootstrapping anew:
#                for repeating the test quickly; the published results use a fresh bootstrap
#   --shot PNG   where to copy the screenshot of the program launched from its menu entry
#                (default: clean-install-shot.png beside the log, in the work folder it prints)
#
# Needs root (chroot, mount and PID namespaces with unshare), mmdebstrap (`apt-get install mmdebstrap`) and
# network access to Debian's archive; takes about 10 minutes and 1.5 GB. It is therefore not part of the
# CTest suite (ctest -L install checks an installed tree without root or network, tests/install/).
#
# What it does: `mmdebstrap --variant=apt --include=ca-certificates bookworm ROOT` (a minimal system: no Qt,
# no VTK, no X), then inside it, one check after the other, each printed with its result:
#   apt-get install ./kinema_*.deb pulls the dependencies (their number, the notable ones, the sizes);
#   kinema --version names /usr/share/kinema; demo, info, analyze and snapshot run;
#   xdg-mime query default text/x-bvh and application/x-kinema-curve-set name the menu entry;
#   the file types of a .bvh, a BVH file without an ending (its HIERARCHY magic) and a .cset;
#   the menu entry, launched with `gio launch` on a .bvh under Xvfb and openbox, opens a window titled
#   with the file; a screenshot of it (import -window root);
#   man kinema shows the page with its COMMANDS section;
#   apt-get remove --purge kinema leaves none of its files and no trace in the MIME and desktop caches.
# Tools the checks need but the package does not pull are installed after the package's own checks
# (the output says which). It stops with a non-zero status at the first failed check.
#
# Every command in the clean system runs in its own PID and mount namespace (unshare), with /proc, /sys
# and /dev mounted in that namespace only: nothing stays mounted and no process outlives a step; the
# desktop step also has its own network namespace, so its Xvfb cannot meet an X server of the host.
# The log and every step's output stay in the work folder it prints (a few hundred KB).
set -euo pipefail

keep=0 base="" shot=""
while [ $# -gt 0 ]; do
  case $1 in
    --keep) keep=1; shift ;;
    --base) base=$2; shift 2 ;;
    --shot) shot=$2; shift 2 ;;
    -h|--help) sed -n '2,/^set -euo/p' "$0" | sed '$d; s/^# \{0,1\}//'; exit 0 ;;
    -*) echo "clean-install-test: unknown option $1 (see --help)" >&2; exit 2 ;;
    *) break ;;
  esac
done
[ $# -ge 1 ] && [ $# -le 2 ] || { echo "usage: $0 [--keep] [--base DIR] [--shot PNG] DEB [ROOT]" >&2; exit 2; }
deb=$(realpath "$1")
[ -f "$deb" ] || { echo "clean-install-test: no package at $1" >&2; exit 2; }
[ "$(id -u)" -eq 0 ] || { echo "clean-install-test: needs root (chroot, mounts, namespaces)" >&2; exit 2; }
command -v unshare >/dev/null || { echo "clean-install-test: needs unshare (util-linux)" >&2; exit 2; }
[ -n "$base" ] || command -v mmdebstrap >/dev/null ||
  { echo "clean-install-test: needs mmdebstrap (apt-get install mmdebstrap)" >&2; exit 2; }

work=$(mktemp -d "${TMPDIR:-/var/tmp}/kinema-clean.XXXXXX")
if [ $# -eq 2 ]; then
  root=$(realpath -m "$2"); own_root=0
else
  root=$work/root; own_root=1
fi
log=$work/log.txt
shot=${shot:-$work/clean-install-shot.png}
app_id=io.github.kinema.Kinema
desktop=/usr/share/applications/$app_id.desktop

cleanup() {
  status=$?
  if [ "$own_root" -eq 1 ] && [ "$keep" -eq 0 ]; then
    rm -rf --one-file-system "$root"
  else
    echo "clean-install-test: the clean system stays in $root"
  fi
  echo "clean-install-test: log in $log"
  exit "$status"
}
trap cleanup EXIT

# Runs a command in the clean system: a new PID namespace (every process in it ends with the step) and a
# private mount namespace holding /proc, /sys and /dev for this step only; a plain environment. The shell
# stays PID 1 of the namespace (xvfb-run as PID 1 never gets Xvfb's "ready" signal). $netns=--net gives a
# step its own network namespace: X servers on the host share the abstract sockets of the host's one.
netns=""
in_root() {
  unshare --pid --fork --kill-child --mount --propagation private $netns -- /bin/sh -c '
    r=$1; shift
    mount -t proc proc "$r/proc" && mount -t sysfs sysfs "$r/sys" && mount --rbind /dev "$r/dev" || exit 125
    chroot "$r" /usr/bin/env -i HOME=/root PATH=/usr/local/bin:/usr/bin:/bin:/usr/sbin:/sbin \
      LANG=C.UTF-8 TERM=dumb DEBIAN_FRONTEND=noninteractive XDG_RUNTIME_DIR=/tmp/runtime-root "$@"' \
    sh "$root" "$@"
}

# Prints one check's result; a failed check shows the end of its output and stops the script.
pass() { printf '[ok]     %s: %s\n' "$1" "$2"; printf '[ok] %s: %s\n' "$1" "$2" >>"$log"; }
fail() {
  printf '[FAILED] %s: %s\n' "$1" "$2"; printf '[FAILED] %s: %s\n' "$1" "$2" >>"$log"
  [ -z "${3:-}" ] || { echo "--- its output (end):"; tail -n 25 "$3"; }
  exit 1
}
# run NAME OUT CMD...: runs CMD in the clean system with its output in OUT (and the log); fails NAME if it fails.
run() {
  local name=$1 out=$2; shift 2
  echo "== $name: $*" >>"$log"
  if in_root "$@" >"$out" 2>&1; then cat "$out" >>"$log"; else cat "$out" >>"$log"; fail "$name" "'$*' failed" "$out"; fi
}
installed() { in_root dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q "install ok installed"; }

echo "clean-install-test: $(basename "$deb") in a clean bookworm system at $root (work folder $work)"

# 1. The clean system.
if [ -n "$base" ]; then
  mkdir -p "$root"; [ -z "$(ls -A "$root")" ] || fail "clean system" "$root is not empty"
  cp -a "$base"/. "$root"/
  pass "clean system" "copied from $base"
else
  mmdebstrap --variant=apt --include=ca-certificates bookworm "$root" >"$work/mmdebstrap.txt" 2>&1 ||
    fail "clean system" "mmdebstrap failed" "$work/mmdebstrap.txt"
  pass "clean system" "mmdebstrap --variant=apt --include=ca-certificates bookworm"
fi
# No service starts inside the chroot (a package's postinst would otherwise start dbus and the like).
printf '#!/bin/sh\nexit 101\n' >"$root/usr/sbin/policy-rc.d"; chmod 755 "$root/usr/sbin/policy-rc.d"
mkdir -p -m 700 "$root/tmp/runtime-root"
before=$(in_root dpkg-query -W -f='${binary:Package}\n' | wc -l)
for p in libqt5core5a libvtk9.1 xdg-utils shared-mime-info desktop-file-utils xvfb; do
  if installed "$p"; then fail "clean system" "$p is already installed: not a clean system"; fi
done
pass "clean system" "$before packages, none of Qt, VTK, X, xdg-utils, shared-mime-info, desktop-file-utils"

# 2. The package with its dependencies, as a user installs it.
cp "$deb" "$root/tmp/"
pkg=/tmp/$(basename "$deb")
run "apt-get update" "$work/update.txt" apt-get update
run "apt install ./$(basename "$deb")" "$work/install.txt" apt-get install -y "$pkg"
new=$(sed -n 's/.* \([0-9]*\) newly installed.*/\1/p' "$work/install.txt")
space=$(sed -n 's/^After this operation, \(.*\) of additional disk space will be used./\1/p' "$work/install.txt")
installed kinema || fail "apt install" "kinema is not installed afterwards" "$work/install.txt"
size=$(in_root dpkg-query -W -f='${Installed-Size}' kinema)
after=$(in_root dpkg-query -W -f='${binary:Package}\n' | wc -l)
pass "apt install" "$new packages newly installed ($((new - 1)) besides kinema; $before -> $after), $space of disk space, kinema itself ${size} KiB"
notable=()
for p in libqt5widgets5 libqt5svg5 libvtk9.1 libvtk9.1-qt libopenimageio2.4 libhidapi-hidraw0 libgl1-mesa-dri \
         xvfb xauth xdg-utils shared-mime-info desktop-file-utils hicolor-icon-theme fonts-dejavu-core; do
  if installed "$p"; then notable+=("$p"); else notable+=("(no $p)"); fi
done
pass "dependencies" "${notable[*]}"
in_root dpkg -L kinema >"$work/kinema.list"
in_root sh -c 'dpkg -L kinema | while read -r p; do [ -d "$p" ] || echo "$p"; done' >"$work/kinema.files"
pass "dpkg -L kinema" "$(wc -l <"$work/kinema.files") files (list in $work/kinema.files)"

# 3. The command line.
run "kinema --version" "$work/version.txt" kinema --version
grep -q '^Resources: /usr/share/kinema (installed)$' "$work/version.txt" ||
  fail "kinema --version" "does not name /usr/share/kinema (installed)" "$work/version.txt"
pass "kinema --version" "$(tr '\n' ' ' <"$work/version.txt")"
run "kinema demo normal" "$work/demo.txt" kinema demo normal -o /tmp/n.bvh
head -c 9 "$root/tmp/n.bvh" | grep -q '^HIERARCHY$' || fail "kinema demo normal" "/tmp/n.bvh is not a BVH file"
pass "kinema demo normal -o /tmp/n.bvh" "$(stat -c %s "$root/tmp/n.bvh") bytes"
run "kinema info" "$work/info.txt" kinema info /tmp/n.bvh
pass "kinema info /tmp/n.bvh" "$(grep -ciE 'frame' "$work/info.txt") lines about frames, $(wc -l <"$work/info.txt") lines"
run "kinema analyze" "$work/analyze.txt" kinema analyze /tmp/n.bvh
pass "kinema analyze /tmp/n.bvh" "$(wc -l <"$work/analyze.txt") lines"
# The drawing commands start their own X server (the package recommends xvfb and xauth) and draw with OpenGL.
run "kinema snapshot" "$work/snapshot.txt" kinema snapshot /tmp/n.bvh -o /tmp/snapshot.png
head -c 8 "$root/tmp/snapshot.png" | od -An -c | grep -q 'P   N   G' || fail "kinema snapshot" "no PNG written" "$work/snapshot.txt"
pass "kinema snapshot /tmp/n.bvh -o /tmp/snapshot.png" "$(stat -c %s "$root/tmp/snapshot.png") bytes, without a display"

# 4. The file types and the default application, first with what the package pulled.
default_query() {  # default_query TYPE: xdg-mime must name the menu entry
  run "xdg-mime query default $1" "$work/default.txt" xdg-mime query default "$1"
  [ "$(cat "$work/default.txt")" = "$app_id.desktop" ] || fail "xdg-mime query default $1" "names '$(cat "$work/default.txt")'"
  pass "xdg-mime query default $1${2:+ ($2)}" "$(cat "$work/default.txt")"
}
if installed xdg-utils; then
  # Without desktop-file-utils there is no mimeinfo.cache: xdg-mime then reads the .desktop files' MimeType.
  installed desktop-file-utils || default_query text/x-bvh "without desktop-file-utils"
fi
extra=()
for p in xdg-utils shared-mime-info desktop-file-utils; do installed "$p" || extra+=("$p"); done
if [ ${#extra[@]} -gt 0 ]; then
  run "install ${extra[*]}" "$work/extra.txt" apt-get install -y "${extra[@]}"
  pass "not pulled by the package" "${extra[*]}: installed for the checks below"
else
  pass "pulled by the package" "xdg-utils, shared-mime-info and desktop-file-utils"
fi
[ -f "$root/usr/share/mime/text/x-bvh.xml" ] || fail "MIME database" "no /usr/share/mime/text/x-bvh.xml (update-mime-database did not run)"
grep -q "text/x-bvh=.*$app_id.desktop" "$root/usr/share/applications/mimeinfo.cache" 2>/dev/null ||
  fail "desktop database" "mimeinfo.cache does not list $app_id.desktop for text/x-bvh"
pass "caches" "update-mime-database and update-desktop-database ran (dpkg triggers)"
for t in text/x-bvh application/x-kinema-curve-set; do default_query "$t"; done
cp "$root/tmp/n.bvh" "$root/tmp/walk-without-ending"
cp "$root/usr/share/kinema/demos/normal.cset" "$root/tmp/n.cset"
# Without a desktop session xdg-mime asks mimetype (libfile-mimeinfo-perl, which xdg-utils recommends) or
# file(1); in GNOME it asks gio. Both read the shared-mime-info database.
filetype() {  # filetype FILE EXPECTED [ENV...]
  local f=$1 want=$2; shift 2
  echo "== xdg-mime query filetype $f ($*)" >>"$log"
  got=$(in_root env "$@" xdg-mime query filetype "$f" 2>>"$log" || true)
  [ "$got" = "$want" ] || fail "xdg-mime query filetype $f${1:+ ($1)}" "gives '$got', not $want"
  pass "xdg-mime query filetype $f${1:+ ($1)}" "$got"
}
filetype /tmp/n.bvh text/x-bvh
filetype /tmp/n.cset application/x-kinema-curve-set
if ! installed libglib2.0-bin; then
  run "install libglib2.0-bin" "$work/glib.txt" apt-get install -y --no-install-recommends libglib2.0-bin
  pass "not pulled by the package" "libglib2.0-bin (gio): installed for the checks below"
fi
filetype /tmp/n.bvh text/x-bvh XDG_CURRENT_DESKTOP=GNOME
filetype /tmp/walk-without-ending text/x-bvh XDG_CURRENT_DESKTOP=GNOME
filetype /tmp/n.cset application/x-kinema-curve-set XDG_CURRENT_DESKTOP=GNOME
run "gio mime text/x-bvh" "$work/giomime.txt" gio mime text/x-bvh
grep -q "Default application for .text/x-bvh.: $app_id.desktop" "$work/giomime.txt" ||
  fail "gio mime text/x-bvh" "does not name $app_id.desktop" "$work/giomime.txt"
pass "gio mime text/x-bvh" "default $app_id.desktop"

# 5. The menu entry, launched as a desktop launches it, under Xvfb with a window manager.
tools=()
for p in xvfb xauth openbox imagemagick x11-utils; do installed "$p" || tools+=("$p"); done
if [ ${#tools[@]} -gt 0 ]; then
  run "install ${tools[*]}" "$work/tools.txt" apt-get install -y --no-install-recommends "${tools[@]}"
  pass "not pulled by the package" "${tools[*]}: installed for the desktop check"
fi
run "desktop-file menu entry" "$work/entry.txt" grep -E '^(Exec|Icon|MimeType)=' "$desktop"
pass "menu entry" "$(tr '\n' ' ' <"$work/entry.txt")"
# gio launch starts the entry's Exec line (kinema %f) with the file, as a file manager's double-click does.
cat >"$root/tmp/launch.sh" <<'EOF'
set -u
openbox >/tmp/openbox.txt 2>&1 &
sleep 2
gio launch /usr/share/applications/io.github.kinema.Kinema.desktop /tmp/n.bvh >/tmp/launch.txt 2>&1 || exit 3
for i in $(seq 1 90); do   # wait for the main window (up to 90 s: software OpenGL on a busy machine)
  xwininfo -root -tree >/tmp/tree.txt 2>/dev/null
  grep -q 'n\.bvh.*("kinema"' /tmp/tree.txt && break
  sleep 1
done
grep -q 'n\.bvh.*("kinema"' /tmp/tree.txt || exit 4
sleep 10                   # let the first frame draw
import -window root /tmp/shot.png || exit 5
EOF
echo "== gio launch under xvfb-run" >>"$log"
set +e
netns=--net
in_root xvfb-run -a -s "-screen 0 1280x800x24 -noreset" sh /tmp/launch.sh >"$work/xvfb.txt" 2>&1
status=$?
netns=""
set -e
cat "$work/xvfb.txt" "$root/tmp/launch.txt" >>"$log" 2>/dev/null || true
case $status in
  0) ;;
  3) fail "gio launch $desktop /tmp/n.bvh" "gio launch failed" "$root/tmp/launch.txt" ;;
  4) cat "$root/tmp/tree.txt" >>"$log" 2>/dev/null || true
     fail "gio launch $desktop /tmp/n.bvh" "no window of class kinema titled with n.bvh within 90 s" "$work/xvfb.txt" ;;
  *) fail "gio launch $desktop /tmp/n.bvh" "xvfb-run ended with status $status" "$work/xvfb.txt" ;;
esac
title=$(grep -o '"[^"]*n\.bvh[^"]*": ("kinema"[^)]*)' "$root/tmp/tree.txt" | head -n 1)
pass "gio launch $desktop /tmp/n.bvh" "window $title"
cp "$root/tmp/shot.png" "$shot"
pass "screenshot" "$shot ($(stat -c %s "$shot") bytes)"

# 6. The man page.
installed man-db || { run "install man-db" "$work/mandb.txt" apt-get install -y --no-install-recommends man-db
                      pass "not pulled by the package" "man-db: installed for the man page check"; }
run "man kinema" "$work/man.txt" sh -c 'MANPAGER=cat MANWIDTH=100 man kinema'
grep -q '^COMMANDS' "$work/man.txt" || fail "man kinema" "no COMMANDS section" "$work/man.txt"
pass "man kinema" "$(wc -l <"$work/man.txt") lines, $(grep -m1 -A1 '^NAME' "$work/man.txt" | tail -n 1 | sed 's/^ *//')"

# 7. Removal: none of the package's files, and nothing of it in the caches its triggers rebuilt.
run "apt-get remove --purge kinema" "$work/remove.txt" apt-get remove --purge -y kinema
installed kinema && fail "apt-get remove --purge kinema" "kinema is still installed"
left=$(while read -r p; do [ -e "$root$p" ] && echo "$p"; done <"$work/kinema.files" || true)
[ -z "$left" ] || fail "no file left" "still there: $left"
gone_dirs=$(grep -i kinema "$work/kinema.list" | while read -r p; do [ -e "$root$p" ] && echo "$p"; done || true)
[ -z "$gone_dirs" ] || fail "no file left" "folders still there: $gone_dirs"
pass "no file left" "none of the $(wc -l <"$work/kinema.files") files of dpkg -L kinema, no kinema folder"
traces=$(cd "$root" && find usr etc var/lib -xdev -iname '*kinema*' 2>/dev/null; \
         grep -rls -e kinema -e x-bvh usr/share/mime usr/share/applications usr/share/icons etc/xdg 2>/dev/null || true)
[ -z "$traces" ] || fail "no trace left" "$(echo "$traces" | tr '\n' ' ')"
pass "no trace left" "no *kinema* under /usr, /etc, /var/lib; no kinema or x-bvh in the MIME database (mime.cache too), mimeinfo.cache or the icon folders"
user=$(cd "$root" && find root -iname '*kinema*' 2>/dev/null | tr '\n' ' ')
[ -z "$user" ] || pass "user files (not the package's)" "$user(the program's own settings and data, as for any program)"
echo "clean-install-test: all checks passed"
