#!/usr/bin/env bash
# The experiments of docs/fleets.md (farlab-headless from a Release build on PATH). Each writes
# its folder here; docs/results/fleets/tables.py prints the page's tables from them.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")"
spreading=(--dynamic --every 5 --p-burn 0.3 --wind-to SE --wind-speed 5 --unseen 0)
farlab-headless experiment --presets forest10 --pois 16 --planners qlearning,ga,oracle --seeds 20 --fleet 1,2,3 --out static-forest10
farlab-headless experiment --presets forest12 --pois 32 --planners qlearning,ga,oracle --seeds 20 --fleet 1,2,3 --out static-forest12
farlab-headless experiment --presets forest10 --pois 16 --planners qlearning,ga,oracle,mpc --seeds 20 --fleet 1,2,3 "${spreading[@]}" --out spreading-forest10
farlab-headless experiment --presets forest10 --pois 16 --planners ddqn,a2c --seeds 10 --fleet 1,2,3 --out deep-static-forest10
farlab-headless experiment --presets forest12 --pois 32 --planners qlearning,ga,oracle,mpc --seeds 20 --fleet 1,2,3 "${spreading[@]}" --out spreading-forest12
