#!/usr/bin/python3
"""docs/fleets.md's tables from the experiments' fleet.csv files: per planner and fleet size,
PoIs rescued and lost, makespan, EC and UAVs landed (means over the seeds), and the rescues as a
share of the oracle's fleet of the same size.
    docs/results/fleets/tables.py docs/results/fleets/static-forest10 ..."""
import csv
import sys

for folder in sys.argv[1:]:
    rows = list(csv.DictReader(open(f"{folder}/fleet.csv")))
    oracle = {r["fleet"]: float(r["rescued_mean"]) for r in rows if r["planner"] == "oracle"}
    print(f"\n{folder.rsplit('/', 1)[-1]}, {rows[0]['seeds']} seeds\n")
    print("| planner | UAVs | rescued | of the oracle's | lost | makespan | EC | landed |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|")
    for r in rows:
        share = float(r["rescued_mean"]) / oracle[r["fleet"]] if oracle.get(r["fleet"]) else float("nan")
        print(f"| {r['planner']} | {r['fleet']} | {float(r['rescued_mean']):.2f} | {share:.0%} | "
              f"{float(r['lost_mean']):.2f} | {float(r['makespan_mean']):.1f} | {float(r['energy_mean']):.3f} | "
              f"{float(r['landed_mean']):.2f} |")
