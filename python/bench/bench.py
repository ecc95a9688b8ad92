#!/usr/bin/env python3
"""Environment steps per second under a random policy, on one core (SPEC section 9's targets):
farlab.VectorEnv (n = 256) including the NumPy round trip, the same with fleets of K = 3 (joint steps), farlab.Env.step from a Python loop,
and the plain-Python environment a user would otherwise write (plain_env.py).

    PYTHONPATH=build/python /usr/bin/python3 python/bench/bench.py [--seconds 3] [--preset forest8]
"""

import argparse
import itertools
import os
import pathlib
import sys
import time

import numpy as np

import farlab

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
from plain_env import PlainEnv  # noqa: E402


def timed(seconds, run):
    """Calls run() (which returns the env steps it took) until `seconds` of this process's CPU time have
    passed: steps per CPU second, i.e. on one core, whatever else the machine runs (the module uses one
    thread). Also the wall-clock rate."""
    steps, cpu, wall = 0, time.process_time(), time.perf_counter()
    while time.process_time() - cpu < seconds:
        steps += run()
    return steps / (time.process_time() - cpu), steps / (time.perf_counter() - wall)


def vector_env(scenario, n, copy, seconds, draw_each_call=False, fleet=1):
    """Random actions drawn beforehand, a row per call, as the Python loop below does: what is timed is
    the environment and the NumPy round trip. With draw_each_call, the policy also draws them each call
    (NumPy's generator then takes about 5 us of a call). With fleet=K each environment is a fleet of K
    UAVs (SPEC section 10) taking (n, K) actions; a step counts once per environment (a joint step)."""
    envs = farlab.VectorEnv(scenario, n, copy=copy, fleet=fleet)
    rng = np.random.default_rng(0)
    shape = (n,) if fleet == 1 else (n, fleet)
    rows = itertools.cycle(rng.integers(0, 5, (1000,) + shape))

    def run():
        for _ in range(100):
            envs.step(rng.integers(0, 5, shape) if draw_each_call else next(rows))  # every output array each call
        return 100 * n

    return timed(seconds, run)


def python_loop(env, seconds):
    actions = np.random.default_rng(0).integers(0, 5, 100_000).tolist()

    def run():
        for action in actions:
            obs, reward, terminated, truncated, info = env.step(action)
            if terminated or truncated:
                env.reset()
        return len(actions)

    env.reset()
    return timed(seconds, run)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seconds", type=float, default=3.0, help="time per measurement")
    parser.add_argument("--preset", default="forest8", help="the field: this preset's first row, seed 1")
    parser.add_argument("-n", type=int, default=256, help="VectorEnv size")
    parser.add_argument("--fleet", type=int, default=3, help="the fleet's size of the fleet rows")
    args = parser.parse_args()
    scenario = farlab.generate(preset=args.preset, seed=1)
    print(f"field {scenario['name']} ({scenario['width']}x{scenario['height']}), random policy, "
          f"{args.seconds:g} CPU s each; load average before: {os.getloadavg()[0]:.2f}")
    rows = [
        (f"VectorEnv n={args.n}, copy=False", vector_env(scenario, args.n, False, args.seconds), 10e6),
        (f"VectorEnv n={args.n}, copy=True", vector_env(scenario, args.n, True, args.seconds), 10e6),
        ("  the same, actions drawn per call", vector_env(scenario, args.n, True, args.seconds, True), None),
        (f"VectorEnv n={args.n}, K={args.fleet}, copy=False",
         vector_env(scenario, args.n, False, args.seconds, fleet=args.fleet), None),
        (f"VectorEnv n={args.n}, K={args.fleet}, copy=True",
         vector_env(scenario, args.n, True, args.seconds, fleet=args.fleet), None),
        ("Env.step, Python loop", python_loop(farlab.Env(scenario), args.seconds), 1e6),
        ("plain-Python env, Python loop", python_loop(PlainEnv(scenario), args.seconds), None),
    ]
    print(f"{'':<34} {'per CPU second':>16} {'wall clock':>12}")
    for name, (rate, wall), target in rows:
        verdict = "" if target is None else f"  (target {target / 1e6:g} M: {'met' if rate >= target else 'MISSED'})"
        print(f"{name:<34} {rate / 1e6:10.3f} M/s {wall / 1e6:10.3f} M/s{verdict}")
    print(f"load average after: {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()
