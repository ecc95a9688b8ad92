#!/usr/bin/env bash
# Tuned Q-learning on Forest10 (16, 8, 4), seed 1, under five weightings of the reward it learns
# from, each flight placed on the field's exact front beside the oracle's best and return flights.
set -euo pipefail
fh=${FH:-build/headless/farlab-headless}
out=${1:?usage: weights.sh OUTPUT_FOLDER}
mkdir -p "$out"
"$fh" generate --preset forest10 --pois 16 --seed 1 -o "$out/field.json"
run() {  # name planner preset settings...
  local name=$1 planner=$2 preset=$3; shift 3
  local sets=()
  for s in "$@"; do sets+=(--set "$s"); done
  "$fh" train --scenario "$out/field.json" --planner "$planner" --preset "$preset" --seed 1 "${sets[@]}" \
    --out "$out/$name" > /dev/null
}
run paper-weights qlearning tuned
run hr-x4 qlearning tuned weight_hr=4
run lr-x4 qlearning tuned weight_lr=4
run step-x10 qlearning tuned weight_step=10
run visits-x0.25 qlearning tuned weight_hr=0.25 weight_mr=0.25 weight_lr=0.25
run oracle-best oracle best
run oracle-return oracle return
trajectories=()
for d in paper-weights hr-x4 lr-x4 step-x10 visits-x0.25 oracle-best oracle-return; do
  cp "$out/$d/trajectory.json" "$out/$d.json"  # the figure labels repeated planners by file name
  trajectories+=(--trajectory "$out/$d.json")
done
"$fh" front --scenario "$out/field.json" "${trajectories[@]}" -o "$out/front"
