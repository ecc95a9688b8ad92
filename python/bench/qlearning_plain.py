#!/usr/bin/env python3
"""Tabular Q-learning as a user would write it in plain Python, against farlab's C++ loop.

The same algorithm as planners/qlearning with the `paper` preset (Table III; SPEC section 4):
the state is (UAV cell, visited PoIs), Q starts at 0, no action mask, epsilon-greedy with the
per-episode decay of Eq. 1, the update of Eq. 15 after every step, no bootstrap after the last.
It runs on plain_env.py without observations (PlainEnv.move: a tabular learner needs none), with
a dict Q-table keyed by (cell, visited PoIs as an int bit set) and lists of five floats as rows.

Prints environment steps per CPU second with updates; with --headless it also runs the C++
loop's benchmark on the same field and settings and prints the ratio:

    PYTHONPATH=build/python /usr/bin/python3 python/bench/qlearning_plain.py \\
        --headless build/headless/farlab-headless
"""

import argparse
import json
import os
import pathlib
import random
import subprocess
import sys
import time

import farlab

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from plain_env import PlainEnv  # noqa: E402

BENCHMARK = "qlearning_paper/forest8-alpha0.5-100k"  # headless/bench_qlearning.cpp: the same run in C++


def train(env, episodes, alpha, gamma=0.97, epsilon=1.0, epsilon_min=0.001, decay=0.9996, seed=1):
    """Q-learning with Table III's values but alpha; returns the Q-table and the environment steps taken."""
    rng = random.Random(seed)
    uniform, below = rng.random, rng.randrange
    q_table = {}
    steps = 0
    for _ in range(episodes):
        env.reset()
        q = q_table.setdefault((env.cell, 0), [0.0] * 5)
        done = False
        while not done:
            if uniform() < epsilon:
                action = below(5)
            else:
                action = q.index(max(q))  # the first best on ties, as the C++ planner
            reward, terminated, truncated, _, _ = env.move(action)
            done = terminated or truncated
            if done:
                target = reward
            else:
                key = (env.cell, env.visited_bits)
                next_q = q_table.get(key)
                if next_q is None:
                    next_q = q_table[key] = [0.0] * 5
                target = reward + gamma * max(next_q)
            q[action] += alpha * (target - q[action])  # Eq. 15
            if not done:
                q = next_q
        steps += env.steps
        epsilon = max(epsilon_min, epsilon * decay)  # Eq. 1
    return q_table, steps


def headless_rate(headless):
    """The C++ benchmark's environment steps per second (one run of 100 000 episodes)."""
    out = subprocess.run([headless, "bench", f"--benchmark_filter={BENCHMARK}", "--benchmark_format=json"],
                         check=True, capture_output=True, text=True).stdout
    run = json.loads(out)["benchmarks"][0]
    return run["steps/s"], run["states"]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--episodes", type=int, default=100_000)
    parser.add_argument("--alpha", type=float, default=0.5, help="learning rate (Table III: 0.001)")
    parser.add_argument("--preset", default="forest8", help="the field: this preset's first row, seed 1")
    parser.add_argument("--headless", help="farlab-headless to run the C++ loop's benchmark with")
    args = parser.parse_args()
    scenario = farlab.generate(preset=args.preset, seed=1)
    print(f"field {scenario['name']}, paper preset with alpha {args.alpha:g}, {args.episodes} episodes; "
          f"load average before: {os.getloadavg()[0]:.2f}")
    cpu = time.process_time()
    q_table, steps = train(PlainEnv(scenario), args.episodes, args.alpha)
    seconds = time.process_time() - cpu
    python_rate = steps / seconds
    print(f"plain Python: {steps} environment steps with updates in {seconds:.2f} CPU s: "
          f"{python_rate / 1e6:.3f} M steps/s, {len(q_table)} states")
    if args.headless:
        if args.preset != "forest8" or args.episodes != 100_000 or args.alpha != 0.5:
            sys.exit("--headless compares the benchmark's run: forest8, 100000 episodes, alpha 0.5")
        rate, states = headless_rate(args.headless)
        print(f"farlab C++:   {rate / 1e6:.3f} M steps/s, {states:.0f} states")
        print(f"ratio: {rate / python_rate:.1f}x")
    print(f"load average after: {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()
