# Sourced by the window tests: skip/fail in ctest's terms, and a private Xvfb for the test.
#   start_window_test  a work folder ($work), a private Xvfb and the lab's settings in $work, all
#                      gone at exit, as is a farlab started in the background whose pid is in $farlab_pid
#   start_xvfb WORK    starts Xvfb on a free display (its number in WORK/display), exports DISPLAY
#   stop_xvfb          ends it

skip() {
  echo "SKIP: $*" >&2
  exit 77
}
fail() {
  echo "FAIL: $*" >&2
  exit 1
}

xvfb_pid=""

start_xvfb() {
  local work=$1
  command -v Xvfb >/dev/null || skip "Xvfb not found (Debian package xvfb; scripts/install-deps.sh installs it)"
  command -v xdpyinfo >/dev/null || skip "xdpyinfo not found (Debian package x11-utils; scripts/install-deps.sh installs it)"
  # A random display number well above a developer's own, not -displayfd's lowest free one: CI once
  # met "Failed to open display :0" when a window test took the number another had just given up.
  # -displayfd still tells when the server accepts clients; xdpyinfo then proves a client gets in.
  # -noreset: by default the server resets when its last client leaves (xdpyinfo, or xdotool
  # polling for the window), and the sanitizer pass once met "Failed to open display" just after.
  local attempt display
  for attempt in $(seq 10); do
    display=$((200 + RANDOM % 800))
    [[ -e /tmp/.X$display-lock ]] && continue
    : >"$work/display"
    Xvfb ":$display" -displayfd 3 -noreset -screen 0 1280x800x24 -nolisten tcp 3>"$work/display" >"$work/xvfb.log" 2>&1 &
    xvfb_pid=$!
    for _ in $(seq 100); do
      [[ -s $work/display ]] && break
      kill -0 "$xvfb_pid" 2>/dev/null || break
      sleep 0.1
    done
    if [[ -s $work/display ]] && DISPLAY=":$display" xdpyinfo >/dev/null 2>&1; then
      export DISPLAY=":$display"
      return
    fi
    stop_xvfb
    xvfb_pid=""
  done
  [[ -f $work/xvfb.log ]] && cat "$work/xvfb.log" >&2
  fail "no Xvfb accepted a client in $attempt attempts"
}

stop_xvfb() {
  if [[ -n $xvfb_pid ]]; then
    kill "$xvfb_pid" 2>/dev/null || true
    wait "$xvfb_pid" 2>/dev/null || true
  fi
}

work=""
farlab_pid=""

end_window_test() {
  local status=$?
  # A failed test shows what its X server said: a display the lab could not open is Xvfb's story.
  if ((status != 0 && status != 77)) && [[ -n $work && -s $work/xvfb.log ]]; then
    echo "Xvfb on $DISPLAY said:" >&2
    cat "$work/xvfb.log" >&2
  fi
  [[ -n $farlab_pid ]] && kill "$farlab_pid" 2>/dev/null || true
  stop_xvfb
  [[ -n $work ]] && rm -rf "$work"
}

start_window_test() {
  work=$(mktemp -d)
  trap end_window_test EXIT
  start_xvfb "$work"
  # In a sanitizer build, LeakSanitizer reports ~100 bytes that a system library (loaded by GLFW
  # and the GL driver, unloaded at exit) never frees; with the library unloaded it can be neither
  # attributed nor suppressed. Leaks in our own code are for the unit tests to find.
  export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0"
  # The lab keeps its settings in the test's folder, not the user's.
  export FARLAB_SETTINGS="$work/settings.json"
}
