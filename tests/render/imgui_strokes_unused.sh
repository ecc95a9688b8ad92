#!/usr/bin/env bash
# farlab's pictures never reach libimgui.a's own strokes and convex fills: ImDrawList::AddPolyline
# and AddConvexPolyFilled normalise with rsqrtss, whose bits differ between Intel and AMD
# processors, and every Add* and Path* ImGui strokes or fills with goes through one of them. Runs
# a program under gdb and counts the calls of each, and of ImDrawList::AddRectFilled, which every
# picture makes, to show that the count catches what is called. Calls under ImGui::NewFrame are
# not counted: it lays out ImGui's implicit "Debug" window, which it hides again unused, so that
# nothing of it reaches a picture.
#
# Usage: imgui_strokes_unused.sh PROGRAM [ARGUMENTS...]   (ctest: render_tests --gtest_filter=RenderGolden.*)
# Exit status: 0 pass, 1 fail, 77 skipped (no gdb, or a gdb without Python).
set -euo pipefail

(($# >= 1)) || { echo "usage: imgui_strokes_unused.sh PROGRAM [ARGUMENTS...]" >&2; exit 1; }
command -v gdb >/dev/null || { echo "SKIP: gdb not found (Debian package gdb)"; exit 77; }
gdb -nx -batch -ex 'python print(1)' >/dev/null 2>&1 || { echo "SKIP: this gdb has no Python"; exit 77; }
[[ -x $1 ]] || { echo "FAIL: $1 is not an executable"; exit 1; }

script=$(mktemp --suffix=.py)
trap 'rm -f "$script"' EXIT
cat >"$script" <<'EOF'
import gdb

class Count(gdb.Breakpoint):
    def __init__(self, function):
        super().__init__(function)
        self.function, self.calls = function, 0

    def stop(self):
        frame = gdb.newest_frame().older()
        while frame is not None:
            if (frame.name() or "").startswith("ImGui::NewFrame"):
                return False
            frame = frame.older()
        self.calls += 1
        return False

gdb.execute("set breakpoint pending off")
counts = [Count(f) for f in ("ImDrawList::AddPolyline", "ImDrawList::AddConvexPolyFilled", "ImDrawList::AddRectFilled")]
gdb.execute("run")
for c in counts:
    print("calls %s %d" % (c.function, c.calls))
EOF
# LeakSanitizer cannot run under a debugger (ptrace): in a sanitizer build, leaks stay off here.
log=$(ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0" gdb -nx -batch -x "$script" --args "$@" 2>&1) || true

fail() {
  echo "FAIL: $1"
  echo "$log" | tail -n 30
  exit 1
}
grep -q 'exited normally' <<<"$log" || fail "$* did not run to a normal exit under gdb"
calls() { awk -v f="$1" '$1 == "calls" && $2 == f { print $3 }' <<<"$log"; }
polyline=$(calls ImDrawList::AddPolyline) fill=$(calls ImDrawList::AddConvexPolyFilled)
rect=$(calls ImDrawList::AddRectFilled)
[[ -n $polyline && -n $fill && -n $rect ]] || fail "gdb did not count every function"
((rect > 0)) || fail "ImDrawList::AddRectFilled was never called: the count catches nothing here"
((polyline == 0 && fill == 0)) ||
  fail "ImGui's own tessellation was called: AddPolyline $polyline times, AddConvexPolyFilled $fill times"
echo "PASS: $(basename "$1") called AddRectFilled $rect times, AddPolyline and AddConvexPolyFilled never"
