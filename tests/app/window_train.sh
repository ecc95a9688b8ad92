#!/usr/bin/env bash
# The window's unattended training: under a private Xvfb, farlab --train starts a planner at once
# and --frame-times logs its frames while it trains; a planner that plans at once (the generalist),
# once chosen, flies the field with no Train pressed; an unknown planner or an unwritable log is
# refused with exit status 2 and one line naming it.
#
# Usage: window_train.sh PATH/TO/farlab
# Exit status: 0 pass, 1 fail, 77 skipped (no Xvfb; ctest's SKIP_RETURN_CODE).
set -euo pipefail

farlab=${1:?usage: window_train.sh PATH/TO/farlab}

source "$(dirname "${BASH_SOURCE[0]}")/xvfb.sh"

[[ -x $farlab ]] || fail "$farlab is not an executable"

start_window_test

status=0
timeout 60 "$farlab" --width 1280 --height 720 --train ga --preset paper --quit-after-frames 20 \
  --frame-times "$work/frames.csv" || status=$?
[[ $status -eq 0 ]] || fail "farlab --train ga exited with status $status"
[[ $(head -n 1 "$work/frames.csv") == "seconds,frame_ms,training" ]] || fail "the frame log has no header"
frames=$(($(wc -l <"$work/frames.csv") - 1))
((frames == 20)) || fail "the frame log holds $frames frames, expected 20"
grep -Eq '^[0-9.]+,[0-9.]+,(training|finished)$' "$work/frames.csv" || fail "no frame logged while training"
grep -q '"planner": "ga"' "$work/settings.json" || fail "the planner trained is not remembered"

# The generalist chosen once (--train remembers it), the next window flies the field by itself.
timeout 60 "$farlab" --width 1280 --height 720 --train generalist --quit-after-frames 5 || fail "farlab --train generalist failed"
grep -q '"planner": "generalist"' "$work/settings.json" || fail "the generalist is not remembered"
timeout 60 "$farlab" --width 1280 --height 720 --quit-after-frames 30 --frame-times "$work/at_once.csv" ||
  fail "farlab with the generalist chosen failed"
grep -Eq ',finished$' "$work/at_once.csv" || fail "the generalist did not fly the field without Train: $(tail -n 3 "$work/at_once.csv")"

refused() {  # expected-word, args...
  local word=$1 err=$work/err
  shift
  status=0
  timeout 60 "$farlab" --width 1280 --height 720 --quit-after-frames 5 "$@" 2>"$err" || status=$?
  [[ $status -eq 2 ]] || fail "farlab $* exited with status $status, expected 2"
  [[ $(wc -l <"$err") -eq 1 ]] && grep -q -- "$word" "$err" || fail "farlab $*: expected one line naming $word, got: $(cat "$err")"
}
refused no-such-planner --train no-such-planner
refused no-such-preset --train qlearning --preset no-such-preset
refused "$work/no/such/folder" --frame-times "$work/no/such/folder/frames.csv"
echo "PASS: farlab trained from the command line and logged $frames frames on $DISPLAY"
