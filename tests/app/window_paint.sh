#!/usr/bin/env bash
# The window driven as a user would: under a private Xvfb, xdotool drags the fire tool across the
# field and the no-fly tool along a row below, saves with Ctrl+S and quits with Ctrl+Q; the saved
# scenario must hold the painted fires and no-fly cells (a farlab-scenario/2 file).
#
# Usage: window_paint.sh PATH/TO/farlab
# Exit status: 0 pass, 1 fail, 77 skipped (no Xvfb or xdotool; ctest's SKIP_RETURN_CODE).
set -euo pipefail

farlab=${1:?usage: window_paint.sh PATH/TO/farlab}

source "$(dirname "${BASH_SOURCE[0]}")/xvfb.sh"

command -v xdotool >/dev/null || skip "xdotool not found (Debian package xdotool; scripts/install-deps.sh installs it)"
command -v xwd >/dev/null || skip "xwd not found (Debian package x11-apps; scripts/install-deps.sh installs it)"
command -v convert >/dev/null || skip "ImageMagick's convert not found (Debian package imagemagick)"
[[ -x $farlab ]] || fail "$farlab is not an executable"

start_window_test

# An 8 x 8 field with the base in a corner, one PoI and nothing else.
scenario="$work/field.json"
cat >"$scenario" <<'JSON'
{"format": "farlab-scenario/1", "name": "paint-test", "width": 8, "height": 8, "base": [0, 0],
 "fires": [], "obstacles": [], "pois": [[7, 7]]}
JSON

"$farlab" --scenario "$scenario" --width 1280 --height 720 >"$work/farlab.log" 2>&1 &
farlab_pid=$!
window=""
for _ in $(seq 200); do
  window=$(xdotool search --name '^farlab$' 2>/dev/null | head -n 1) && [[ -n $window ]] && break
  kill -0 "$farlab_pid" 2>/dev/null || { cat "$work/farlab.log" >&2; fail "farlab exited before its window appeared"; }
  sleep 0.1
done
[[ -n $window ]] || fail "no farlab window within 20 s"
xdotool windowmove "$window" 0 0
# Drawn at last: the panels and the field give the window hundreds of colours (a slow start, as
# under the sanitizers on a busy machine, must not lose the first clicks to an undrawn window).
colours=0
for _ in $(seq 120); do
  colours=$(xwd -silent -id "$window" 2>/dev/null | convert xwd:- -format '%k' info: 2>/dev/null || echo 0)
  ((colours > 50)) && break
  sleep 0.25
done
((colours > 50)) || fail "the window drew nothing within 30 s ($colours colours)"
sleep 0.5

# The field view fills the middle of the window: drag across its centre with the fire tool (F).
read -r x y < <(xdotool getwindowgeometry --shell "$window" | awk -F= '/^X=/{x=$2} /^Y=/{y=$2} END{print x, y}')
cx=$((x + 610))
cy=$((y + 360))
# ImGui 1.86 samples key states once a frame: hold each key down across frames, as a hand does.
press() {
  xdotool keydown "$@"
  sleep 0.2
  xdotool keyup "$@"
  sleep 0.2
}
xdotool mousemove "$cx" "$cy"
sleep 0.3
press f
xdotool mousedown 1
for dx in 10 20 30 40 50 60; do
  xdotool mousemove $((cx + dx)) "$cy"
  sleep 0.1
done
xdotool mouseup 1
sleep 0.3
press x
xdotool mousemove "$cx" $((cy + 80))
sleep 0.3
xdotool mousedown 1
for dx in 10 20 30 40 50 60; do
  xdotool mousemove $((cx + dx)) $((cy + 80))
  sleep 0.1
done
xdotool mouseup 1
sleep 0.3
press ctrl+s
press ctrl+q
for _ in $(seq 100); do
  kill -0 "$farlab_pid" 2>/dev/null || break
  sleep 0.1
done
kill -0 "$farlab_pid" 2>/dev/null && fail "farlab did not quit on Ctrl+Q"
status=0
wait "$farlab_pid" || status=$?
farlab_pid=""
[[ $status -eq 0 ]] || { cat "$work/farlab.log" >&2; fail "farlab exited with status $status"; }

fires=$(tr -d ' \n' <"$scenario" | sed -n 's/.*"fires":\[\(.*\)\],"obstacles".*/\1/p' | { grep -o "\[" || true; } | wc -l)
((fires >= 1)) || { cat "$scenario" >&2; fail "the saved scenario holds no fire"; }
no_fly=$(tr -d ' \n' <"$scenario" | sed -n 's/.*"no_fly":\[\(.*\)\],"params".*/\1/p' | { grep -o "\[" || true; } | wc -l)
((no_fly >= 1)) || { cat "$scenario" >&2; fail "the saved scenario holds no no-fly cell"; }
grep -q '"format": "farlab-scenario/2"' "$scenario" || fail "the saved file is not a farlab-scenario/2 file"
echo "PASS: painted and saved $fires fire and $no_fly no-fly cell(s) through the window on $DISPLAY"
