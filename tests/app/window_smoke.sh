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

start_window_test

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
