#!/usr/bin/env bash
# Smoke test of the window: start a private Xvfb, let farlab draw a few frames, and check that the
# screenshot it writes has the window's size and is not blank.
#
# Usage: window_smoke.sh PATH/TO/farlab
# Exit status: 0 pass, 1 fail, 77 skipped (no Xvfb or ImageMagick; ctest's SKIP_RETURN_CODE).
set -euo pipefail

farlab=${1:?usage: window_smoke.sh PATH/TO/farlab}
frames=5
expected_size="1280x720"

source "$(dirname "${BASH_SOURCE[0]}")/xvfb.sh"

command -v identify >/dev/null || skip "ImageMagick's identify not found (Debian package imagemagick)"
[[ -x $farlab ]] || fail "$farlab is not an executable"

work=$(mktemp -d)
cleanup() {
  stop_xvfb
  rm -rf "$work"
}
trap cleanup EXIT
start_xvfb "$work"

# In a sanitizer build, LeakSanitizer reports ~100 bytes that a system library (loaded by GLFW and
# the GL driver, unloaded at exit) never frees; with the library unloaded it can be neither
# attributed nor suppressed. Leaks in our own code are for the unit tests to find.
export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0"
# The lab keeps its settings in the test's folder, not the user's.
export FARLAB_SETTINGS="$work/settings.json"

shot="$work/shot.png"
status=0
timeout 60 "$farlab" --width 1280 --height 720 --quit-after-frames "$frames" --screenshot "$shot" || status=$?
[[ $status -eq 0 ]] || fail "farlab --quit-after-frames $frames exited with status $status (display $DISPLAY)"
[[ -s $shot ]] || fail "farlab wrote no screenshot"

read -r size colours < <(identify -format '%wx%h %k\n' "$shot")
[[ $size == "$expected_size" ]] || fail "screenshot is $size, expected $expected_size"
# The clear colour alone is one colour; the lab's panels and field add hundreds more.
((colours > 1)) || fail "screenshot is blank: $colours unique colour(s)"
echo "PASS: farlab drew $frames frames on $DISPLAY; screenshot $size with $colours unique colours"
