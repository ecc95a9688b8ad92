#!/usr/bin/env python3
"""DDQN gradient steps per second in PyTorch on the CPU, to set beside farlab's C++ step.

The same step as planners/ddqn (DoubleQLearner::update) with its default values: the Q-network
449-64-64-5 (forest8 with 16 PoIs: seven observation planes of 8 x 8 and the battery), Adam at
1e-3, the Huber loss (delta 1), the double-DQN target (the online network picks a', the target
network values it, gamma 0.99), the gradient's global norm clipped at 10, batch 512 drawn from a
memory of 5000 transitions of random flights. Replay is uniform here (index draws), where
farlab's is prioritized (sum tree sampling and priority updates are in its time, not in this).
The batch's inputs are gathered from a tensor of stored observations: farlab instead writes
them from the stored states each step, also in its time.

PyTorch is not a farlab dependency (Debian's python3-torch, installed for this comparison
only); without it the script says so and exits with status 0.

    PYTHONPATH=build/python /usr/bin/python3 python/bench/ddqn_torch.py [--seconds 5]
    taskset -c 1 build/headless/farlab-headless bench --benchmark_filter='ddqn_update/forest8/batch:512'
"""

import argparse
import os
import sys
import time

try:
    import torch
except ImportError:
    print("ddqn_torch.py: PyTorch is not installed (python3-torch); nothing to compare", file=sys.stderr)
    sys.exit(0)

import numpy as np

import farlab

MEMORY, GAMMA, HUBER, CLIP = 5000, 0.99, 1.0, 10.0


def memory_of_random_flights(scenario):
    """Inputs, actions, rewards, next inputs and ends of MEMORY random steps: the first seven
    planes and the battery, 449 floats, as planners/network_input writes them on a static field."""
    env = farlab.Env(scenario)
    rng = np.random.default_rng(1)

    def features(obs):
        return np.concatenate([obs[:7].ravel(), obs[7, :1, :1].ravel()])

    obs, _ = env.reset()
    states, actions, rewards, nexts, ends = [], [], [], [], []
    for _ in range(MEMORY):
        a = int(rng.integers(0, 5))
        nxt, reward, terminated, truncated, _ = env.step(a)
        states.append(features(obs))
        actions.append(a)
        rewards.append(reward)
        nexts.append(features(nxt))
        ends.append(terminated)
        obs = env.reset()[0] if terminated or truncated else nxt
    def as_tensor(rows, dtype):
        return torch.tensor(np.array(rows), dtype=dtype)

    return (as_tensor(states, torch.float32), as_tensor(actions, torch.int64), as_tensor(rewards, torch.float32),
            as_tensor(nexts, torch.float32), as_tensor(ends, torch.float32))


def network(inputs):
    return torch.nn.Sequential(torch.nn.Linear(inputs, 64), torch.nn.ReLU(), torch.nn.Linear(64, 64),
                               torch.nn.ReLU(), torch.nn.Linear(64, 5))


def updates_per_second(memory, batch, seconds):
    states, actions, rewards, nexts, ends = memory
    torch.manual_seed(1)
    online = network(states.shape[1])
    target = network(states.shape[1])
    target.load_state_dict(online.state_dict())
    adam = torch.optim.Adam(online.parameters(), lr=1e-3)
    huber = torch.nn.HuberLoss(delta=HUBER)

    def update():
        i = torch.randint(0, MEMORY, (batch,))
        s, a, r, s2, end = states[i], actions[i], rewards[i], nexts[i], ends[i]
        with torch.no_grad():
            a2 = online(s2).argmax(1, keepdim=True)  # Eq. 19: the online network picks a'
            y = r + GAMMA * (1 - end) * target(s2).gather(1, a2).squeeze(1)  # the target network values it
        q = online(s).gather(1, a.unsqueeze(1)).squeeze(1)
        loss = huber(q, y)
        adam.zero_grad(set_to_none=True)
        loss.backward()
        torch.nn.utils.clip_grad_norm_(online.parameters(), CLIP)
        adam.step()

    for _ in range(20):  # warm up the allocator and the kernels
        update()
    count, cpu, wall = 0, time.process_time(), time.perf_counter()
    while time.perf_counter() - wall < seconds:
        update()
        count += 1
    return count / (time.perf_counter() - wall), count / (time.process_time() - cpu)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seconds", type=float, default=5.0, help="time per measurement")
    parser.add_argument("--batch", type=int, default=512)
    args = parser.parse_args()
    scenario = farlab.generate(preset="forest8", seed=1)
    memory = memory_of_random_flights(scenario)
    default_threads = torch.get_num_threads()
    print(f"PyTorch {torch.__version__}, field {scenario['name']}, network {memory[0].shape[1]}-64-64-5, "
          f"batch {args.batch}, memory {MEMORY}; load average before: {os.getloadavg()[0]:.2f}")
    for threads in sorted({1, default_threads, os.cpu_count() or 1}):
        torch.set_num_threads(threads)
        wall, cpu = updates_per_second(memory, args.batch, args.seconds)
        print(f"{threads} thread{'s' if threads > 1 else ''}{' (default)' if threads == default_threads else ''}: "
              f"{wall:.0f} updates/s wall clock, {1e3 / wall:.2f} ms each ({cpu:.0f} per CPU second)")
    print(f"load average after: {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()
