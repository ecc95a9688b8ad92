#!/usr/bin/env python3
"""Tabular Q-learning (the paper's Eq. 15) written in Python on farlab.Env.

The state is SPEC section 4's tabular one, (UAV cell, visited PoIs): env.cell and env.visited.

    PYTHONPATH=build/python /usr/bin/python3 examples/q_learning.py [--episodes 3000] [--scenario FILE]
"""

import argparse

import numpy as np

import farlab


def train(env, episodes, alpha=0.5, discount=0.95, seed=0):
    """Q-values by state, learned epsilon-greedily; epsilon falls linearly to 0.05 over 80% of the episodes."""
    rng = np.random.default_rng(seed)
    q = {}
    for episode in range(episodes):
        env.reset()
        state = (env.cell, env.visited)
        epsilon = max(0.05, 1.0 - episode / (0.8 * episodes))
        done = False
        while not done:
            values = q.setdefault(state, np.zeros(5))
            action = int(rng.integers(5)) if rng.random() < epsilon else int(np.argmax(values))
            _, reward, terminated, truncated, _ = env.step(action)
            after = (env.cell, env.visited)
            target = reward if terminated else reward + discount * q.setdefault(after, np.zeros(5)).max()
            values[action] += alpha * (target - values[action])  # Eq. 15
            state, done = after, terminated or truncated
    return q


def greedy_episode(env, q):
    """Flies the greedy policy from the base; returns the episode's metrics."""
    env.reset()
    while not env.done:
        env.step(int(np.argmax(q.get((env.cell, env.visited), np.zeros(5)))))
    return env.metrics()


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", help="scenario file (default: a 5x5 field with 3 PoIs)")
    parser.add_argument("--episodes", type=int, default=3000)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    scenario = args.scenario or farlab.generate(size=(5, 5), pois=3, fires=2, obstacles=1, seed=1)
    env = farlab.Env(scenario, seed=args.seed)
    q = train(env, args.episodes, seed=args.seed)
    m = greedy_episode(env, q)
    print(f"coverage {m['coverage']:.3f}  safety {m['safety']:.3f}  energy {m['energy']:.3f}  "
          f"steps {m['steps']}  returned {m['returned']}  ({len(q)} states)")


if __name__ == "__main__":
    main()
