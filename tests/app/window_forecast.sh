#!/usr/bin/env bash
# The forecast overlay driven as a user would: under a private Xvfb, a spreading fire is opened, R
# turns the overlay on and off again, and the window's pixels in the forecast's deep red (a cell
# sure to burn) are counted each time: none before, the field's burnable cells after, none again.
#
# Usage: window_forecast.sh PATH/TO/farlab
# Exit status: 0 pass, 1 fail, 77 skipped (no Xvfb or xdotool; ctest's SKIP_RETURN_CODE).
set -euo pipefail

farlab=${1:?usage: window_forecast.sh PATH/TO/farlab}

source "$(dirname "${BASH_SOURCE[0]}")/xvfb.sh"

command -v xdotool >/dev/null || skip "xdotool not found (Debian package xdotool; scripts/install-deps.sh installs it)"
command -v xwd >/dev/null || skip "xwd not found (Debian package x11-apps; scripts/install-deps.sh installs it)"
command -v convert >/dev/null || skip "ImageMagick's convert not found (Debian package imagemagick)"
[[ -x $farlab ]] || fail "$farlab is not an executable"

start_window_test

# p_burn 1 ticking every step: every member burns the same cells, so within 30 ticks every free
# cell is sure to burn and is drawn in the full deep red (render/palette.h kForecastFire).
scenario="$work/field.json"
cat >"$scenario" <<'JSON'
{"format": "farlab-scenario/2", "name": "forecast-test", "width": 8, "height": 8, "base": [0, 0],
 "fires": [[4, 4]], "obstacles": [], "pois": [[6, 6]],
 "dynamics": {"every": 1, "p_burn": 1.0, "wind_to": "E", "wind_speed": 0.0, "seed": 1, "flee": false}}
JSON
deep_red="#A50F15"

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
colours=0
for _ in $(seq 120); do
  colours=$(xwd -silent -id "$window" 2>/dev/null | convert xwd:- -format '%k' info: 2>/dev/null || echo 0)
  ((colours > 50)) && break
  sleep 0.25
done
((colours > 50)) || fail "the window drew nothing within 30 s ($colours colours)"
sleep 0.5

# The window's pixels of the deep red, exactly.
deep_red_pixels() {
  xwd -silent -id "$window" | convert xwd:- -fill black +opaque "$deep_red" -fill white -opaque "$deep_red" \
    -format '%[fx:round(mean*w*h)]' info:
}
# ImGui 1.86 samples key states once a frame: hold each key down across frames, as a hand does.
press() {
  xdotool keydown "$@"
  sleep 0.2
  xdotool keyup "$@"
  sleep 0.2
}
read -r x y < <(xdotool getwindowgeometry --shell "$window" | awk -F= '/^X=/{x=$2} /^Y=/{y=$2} END{print x, y}')
# Over the field's corner, away from its cells' tooltip.
xdotool mousemove $((x + 300)) $((y + 60))
sleep 0.3
before=$(deep_red_pixels)
press r
shown=0
for _ in $(seq 40); do
  shown=$(deep_red_pixels)
  ((shown > 5000)) && break
  sleep 0.25
done
press r
sleep 0.5
after=$(deep_red_pixels)
((before == 0)) || fail "$before deep red pixels before the overlay was on"
((shown > 5000)) || fail "the forecast overlay drew $shown deep red pixels (expected a field of them)"
((after == 0)) || fail "$after deep red pixels left after the overlay was turned off"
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
echo "PASS: R drew $shown pixels of the forecast's deep red on $DISPLAY, none before or after"
