#!/bin/sh
# Renders Kinema's icon (packaging/icons/io.github.kinema.Kinema.svg) to the hicolor PNG sizes the desktop
# menus use, packaging/icons/hicolor/NxN/apps/io.github.kinema.Kinema.png, and copies it as the window icon
# (resources/ui/icons/kinema.svg). Run after changing the SVG; the PNGs are committed (the build does not
# need librsvg). Needs rsvg-convert (Debian: librsvg2-bin).
set -eu
cd "$(dirname "$0")/.."
svg=packaging/icons/io.github.kinema.Kinema.svg
for size in 16 22 24 32 48 64 128 256 512; do
  dir=packaging/icons/hicolor/${size}x${size}/apps
  mkdir -p "$dir"
  rsvg-convert --width "$size" --height "$size" "$svg" --output "$dir/io.github.kinema.Kinema.png"
done
cp "$svg" resources/ui/icons/kinema.svg
