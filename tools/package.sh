#!/usr/bin/env bash
# Builds Kinema's Debian package, kinema_<version>_amd64.deb, with CPack (packaging/CMakeLists.txt), then
# checks it: lintian, desktop-file-validate and appstreamcli validate on what it installs.
# Usage: tools/package.sh [OUTPUT_DIR]   (default: build/package; the .deb is written there)
# KINEMA_PACKAGE_BUILD sets the build folder (default build/package), KINEMA_JOBS the parallel jobs.
# Install the result with `sudo apt install ./build/package/kinema_<version>_amd64.deb` (docs/install.md).
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh
export CCACHE_DIR=${CCACHE_DIR:-$HOME/.cache/kinema-ccache}
export CCACHE_BASEDIR=$PWD CCACHE_NOHASHDIR=1
build=${KINEMA_PACKAGE_BUILD:-build/package}
out=${1:-$build}
jobs=${KINEMA_JOBS:-$(nproc)}
# The default preset's compiler flags (ccache shares its objects); no tests or benchmarks in the package.
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DKINEMA_WERROR=ON -DKINEMA_BUILD_UI=ON \
  -DKINEMA_BUILD_TESTS=OFF -DKINEMA_BUILD_BENCH=OFF >/dev/null
cmake --build "$build" -j "$jobs"
mkdir -p "$out"
out=$(cd "$out" && pwd)
(cd "$build" && cpack -G DEB -B "$out" >/dev/null)
rm -rf "$out/_CPack_Packages"
deb=$(ls -t "$out"/kinema_*_amd64.deb | head -n 1)
echo "kinema: built $deb"

echo "== lintian"
lintian --info "$deb"
echo "== desktop-file-validate, appstreamcli validate (the files as packaged)"
check=$(mktemp -d)
trap 'rm -rf "$check"' EXIT
dpkg-deb -x "$deb" "$check"
desktop-file-validate "$check"/usr/share/applications/*.desktop
# --no-net: the screenshots' addresses are not fetched (they need the project's public home).
appstreamcli validate --no-net --explain "$check"/usr/share/metainfo/*.metainfo.xml
