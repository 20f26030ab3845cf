#!/bin/sh
# The X server the test suite runs on (tools/test.sh: one Xvfb for all of CTest's parallel tests) must not
# reset when its last client leaves. Without -noreset it does, and a test that connects during the reset
# fails with "could not connect to display" (a CI failure of GlSceneMeshPartTest; xserver issue 1102).
# A reset also clears the root window's properties: this test sets one, disconnects and reads it again.
# While another test holds a connection the server does not reset and this test passes either way; run on
# its own (ctest -R display.) it fails on a server started without -noreset.
set -eu
[ -n "${DISPLAY:-}" ] || { echo "no DISPLAY: run the suite as tools/test.sh does (under xvfb-run)" >&2; exit 1; }
value="kinema-$$"
xprop -root -f KINEMA_NO_RESET_CHECK 8s -set KINEMA_NO_RESET_CHECK "$value"
sleep 0.5  # the server resets once the last client has gone
got=$(xprop -root KINEMA_NO_RESET_CHECK)
xprop -root -remove KINEMA_NO_RESET_CHECK
case "$got" in
  *"\"$value\""*) echo "the X server kept its state between clients" ;;
  *) echo "the X server reset when its last client left (got: $got): start Xvfb with -noreset" >&2; exit 1 ;;
esac
