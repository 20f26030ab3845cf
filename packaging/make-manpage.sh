#!/bin/sh
# Writes Kinema's man page from the program's own help: help2man turns `kinema --help` into NAME, SYNOPSIS,
# DESCRIPTION and OPTIONS, and a COMMANDS section gets every command's `kinema <command> --help` (the
# commands are read from the list `kinema --help` prints, so a new command appears by itself).
# Usage: make-manpage.sh KINEMA VERSION OUT.1   (packaging/CMakeLists.txt runs it at build time)
set -eu
kinema=$1
version=$2
out=$3
here=$(cd "$(dirname "$0")" && pwd)
include=$out.include
# The man page is in English whatever the builder's locale or Kinema's language setting (a fresh settings
# folder).
config=$(mktemp -d)
trap 'rm -rf "$config"' EXIT
export LC_ALL=C.UTF-8 LANG=C.UTF-8 XDG_CONFIG_HOME="$config"
unset LANGUAGE
# The help text is printed verbatim: roff escapes backslashes, and a line starting with . or ' would be a
# request.
roff_verbatim() { sed -e 's/\\/\\e/g' -e "s/^\([.']\)/\\\\\&\1/"; }

commands=$("$kinema" --help | awk '/^Subcommands:/ {on = 1; next} on && /^  [a-z]/ {print $1} on && /^[^ ]/ {on = 0}')
[ -n "$commands" ] || { echo "make-manpage.sh: no commands found in '$kinema --help'" >&2; exit 1; }
{
  cat "$here/kinema.h2m"
  echo "[COMMANDS]"
  printf '%s\n' 'Each command is also described by \fBkinema\fR \fIcommand\fR \fB\-\-help\fR.'
  for c in $commands; do
    echo ".SS \"kinema $c\""
    echo ".nf"
    "$kinema" "$c" --help | roff_verbatim
    echo ".fi"
  done
} > "$include"
help2man --no-info --no-discard-stderr --version-string="$version" \
  --name="clinical joint angles and gait from motion capture" --section=1 \
  --include="$include" --output="$out" "$kinema"
rm -f "$include"
