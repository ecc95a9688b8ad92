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

skip() {
  echo "SKIP: $*" >&2
  exit 77
}
fail() {
  echo "FAIL: $*" >&2
  exit 1
}

command -v Xvfb >/dev/null || skip "Xvfb not found (Debian package xvfb; scripts/install-deps.sh installs it)"
command -v identify >/dev/null || skip "ImageMagick's identify not found (Debian package imagemagick)"
[[ -x $farlab ]] || fail "$farlab is not an executable"

work=$(mktemp -d)
xvfb_pid=""
cleanup() {
  if [[ -n $xvfb_pid ]]; then
    kill "$xvfb_pid" 2>/dev/null || true
    wait "$xvfb_pid" 2>/dev/null || true
  fi
  rm -rf "$work"
}
trap cleanup EXIT

# -displayfd: Xvfb picks a free display number itself and writes it once it accepts clients, so
# parallel tests and a developer's own X server never collide.
Xvfb -displayfd 3 -screen 0 1280x800x24 -nolisten tcp 3>"$work/display" >"$work/xvfb.log" 2>&1 &
xvfb_pid=$!
for _ in $(seq 100); do
  [[ -s $work/display ]] && break
  kill -0 "$xvfb_pid" 2>/dev/null || { cat "$work/xvfb.log" >&2; fail "Xvfb exited before accepting clients"; }
  sleep 0.1
done
display=$(tr -dc '0-9' <"$work/display")
[[ -n $display ]] || { cat "$work/xvfb.log" >&2; fail "Xvfb did not report a display within 10 s"; }

# In a sanitizer build, LeakSanitizer reports ~100 bytes that a system library (loaded by GLFW and
# the GL driver, unloaded at exit) never frees; with the library unloaded it can be neither
# attributed nor suppressed. Leaks in our own code are for the unit tests to find.
export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0"
# The lab keeps its settings in the test's folder, not the user's.
export FARLAB_SETTINGS="$work/settings.json"

shot="$work/shot.png"
status=0
DISPLAY=":$display" timeout 60 "$farlab" --width 1280 --height 720 --quit-after-frames "$frames" --screenshot "$shot" || status=$?
[[ $status -eq 0 ]] || fail "farlab --quit-after-frames $frames exited with status $status (display :$display)"
[[ -s $shot ]] || fail "farlab wrote no screenshot"

read -r size colours < <(identify -format '%wx%h %k\n' "$shot")
[[ $size == "$expected_size" ]] || fail "screenshot is $size, expected $expected_size"
# The clear colour alone is one colour; the lab's panels and field add hundreds more.
((colours > 1)) || fail "screenshot is blank: $colours unique colour(s)"
echo "PASS: farlab drew $frames frames on :$display; screenshot $size with $colours unique colours"
