#!/usr/bin/env python3
"""Double DQN on farlab.VectorEnv with PyTorch (when it is installed; farlab does not need it).

n environments step together in C++; their transitions go into a replay buffer of tensors, and a
small network over the flattened planes learns from it. The greedy policy is then flown on Env.

    PYTHONPATH=build/python /usr/bin/python3 examples/dqn.py [--steps 3000] [--scenario FILE]
"""

import argparse

import numpy as np

import farlab

try:
    import torch
except ImportError:
    torch = None


def network(inputs, hidden=128):
    return torch.nn.Sequential(torch.nn.Flatten(), torch.nn.Linear(inputs, hidden), torch.nn.ReLU(),
                               torch.nn.Linear(hidden, hidden), torch.nn.ReLU(), torch.nn.Linear(hidden, 5))


def train(scenario, steps, n=32, batch=128, hidden=128, sync=250, discount=0.97, lr=1e-3, seed=0):
    """Trains for `steps` calls of VectorEnv.step (n transitions each), a gradient step of `batch` after each
    and the target network synced every `sync` calls; returns the online network."""
    torch.manual_seed(seed)
    rng = np.random.default_rng(seed)
    envs = farlab.VectorEnv(scenario, n, seed=seed, copy=False)
    shape = envs.single_observation_space.shape
    online, target = network(int(np.prod(shape)), hidden), network(int(np.prod(shape)), hidden)
    target.load_state_dict(online.state_dict())
    optimiser = torch.optim.Adam(online.parameters(), lr=lr)
    capacity = 100_000
    buffer_obs = torch.zeros((capacity,) + shape)
    buffer_next = torch.zeros((capacity,) + shape)
    buffer_action = torch.zeros(capacity, dtype=torch.int64)
    buffer_reward = torch.zeros(capacity)
    buffer_end = torch.zeros(capacity)
    filled = position = 0

    obs, _ = envs.reset()
    obs = torch.from_numpy(obs.copy())  # copy=False: the arrays are reused by the next step
    for t in range(steps):
        epsilon = max(0.05, 1.0 - t / (0.6 * steps))
        with torch.no_grad():
            greedy = online(obs).argmax(1).numpy()
        explore = rng.random(n) < epsilon
        actions = np.where(explore, rng.integers(0, 5, n), greedy)
        next_obs, reward, terminated, truncated, info = envs.step(actions)
        after = next_obs.copy()
        if "_final_obs" in info:  # same-step autoreset: the ended episodes' last observations
            ended = info["_final_obs"]
            after[ended] = np.stack(info["final_obs"][ended])
        rows = (position + np.arange(n)) % capacity
        buffer_obs[rows] = obs
        buffer_next[rows] = torch.from_numpy(after)
        buffer_action[rows] = torch.tensor(actions)
        buffer_reward[rows] = torch.tensor(reward, dtype=torch.float32)
        buffer_end[rows] = torch.tensor(terminated, dtype=torch.float32)
        position, filled = (position + n) % capacity, min(filled + n, capacity)
        obs = torch.from_numpy(next_obs.copy())

        if filled >= 1000:
            sample = torch.from_numpy(rng.integers(0, filled, batch))
            with torch.no_grad():  # Double DQN: the online network picks, the target network values
                best = online(buffer_next[sample]).argmax(1, keepdim=True)
                value = target(buffer_next[sample]).gather(1, best).squeeze(1)
                goal = buffer_reward[sample] + discount * (1 - buffer_end[sample]) * value
            q = online(buffer_obs[sample]).gather(1, buffer_action[sample].unsqueeze(1)).squeeze(1)
            loss = torch.nn.functional.smooth_l1_loss(q, goal)
            optimiser.zero_grad()
            loss.backward()
            optimiser.step()
        if t % sync == 0:
            target.load_state_dict(online.state_dict())
    return online


def greedy_episode(scenario, online):
    """Flies the network's greedy policy on Env from the base; returns the episode's metrics."""
    env = farlab.Env(scenario)
    obs, _ = env.reset()
    while not env.done:
        with torch.no_grad():
            action = int(online(torch.from_numpy(obs).unsqueeze(0)).argmax(1))
        obs, *_ = env.step(action)
    return env.metrics()


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", help="scenario file (default: a 5x5 field with 3 PoIs)")
    parser.add_argument("--steps", type=int, default=3000, help="VectorEnv.step calls (32 transitions each)")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    if torch is None:
        raise SystemExit("dqn.py needs PyTorch (Debian: apt-get install python3-torch)")
    torch.set_num_threads(1)
    scenario = args.scenario or farlab.generate(size=(5, 5), pois=3, fires=2, obstacles=1, seed=1)
    m = greedy_episode(scenario, train(scenario, args.steps, seed=args.seed))
    print(f"coverage {m['coverage']:.3f}  safety {m['safety']:.3f}  energy {m['energy']:.3f}  "
          f"steps {m['steps']}  returned {m['returned']}")


if __name__ == "__main__":
    main()
