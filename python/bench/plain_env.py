"""The environment as a user would write it in plain Python and NumPy (SPEC sections 1-4), for two
uses: the benchmark's baseline (bench.py), and an implementation independent of the C++ one that
the tests compare farlab.Env against, step by step.

It takes a scenario as farlab.read_scenario or farlab.generate return it (params in full) and gives
the observations, rewards and ends farlab.Env gives, planes in farlab.PLANES order.
"""

import math

import numpy as np

N, E, S, W, L = range(5)
DX = (0, 1, 0, -1, 0)
DY = (-1, 0, 1, 0, 0)
FIRE, OBSTACLE, HIGH, MODERATE, LOW, UAV, BASE, BATTERY = range(8)
EMPTY_BATTERY = 1e-9  # as sim/episode.h: sums of E_base drift by a few ulps


class PlainEnv:
    def __init__(self, scenario):
        self.width, self.height = scenario["width"], scenario["height"]
        self.p = scenario["params"]
        self.base = tuple(scenario["base"])
        self.blocked = {tuple(c) for c in scenario["fires"]} | {tuple(c) for c in scenario["obstacles"]}
        self.pois = [tuple(c) for c in scenario["pois"]]
        self.poi_at = {c: k for k, c in enumerate(self.pois)}
        fires = [tuple(c) for c in scenario["fires"]]
        self.risk = []
        for x, y in self.pois:  # Eq. 3
            d = math.sqrt(min((fx - x) ** 2 + (fy - y) ** 2 for fx, fy in fires)) if fires else math.inf
            self.risk.append(HIGH if d <= self.p["d_high"] else MODERATE if d <= self.p["d_mod"] else LOW)
        area = self.width * self.height
        self.r_pow = -0.15 / area  # Eq. 14
        self.r_col = -self.p["G"] / area  # Eq. 12
        self.start = np.zeros((8, self.height, self.width), np.float32)
        for x, y in fires:
            self.start[FIRE, y, x] = 1
        for x, y in scenario["obstacles"]:
            self.start[OBSTACLE, y, x] = 1
        for (x, y), risk in zip(self.pois, self.risk):
            self.start[risk, y, x] = 1
        self.start[BASE, self.base[1], self.base[0]] = 1
        self.reset()

    def reset(self):
        self.cell = self.base
        self.steps = 0
        self.collisions = 0
        self.battery = self.p["CE"]
        self.visited = set()
        self.visited_bits = 0  # the same set as an int, bit k for PoI k: a cheap key for a table
        self.unvisited_low = self.risk.count(LOW)
        self.obs = self.start.copy()
        self.obs[UAV, self.cell[1], self.cell[0]] = 1
        self.obs[BATTERY] = 1
        return self.obs.copy(), {}

    def move(self, action):
        """The step without the observation (what a tabular learner needs): reward, terminated,
        truncated, event, reward part."""
        p = self.p
        energy = p["E_base"]
        terminated = False
        if action == L:
            if self.cell == self.base:
                event, part, reward, terminated = "landed", "end", 2.0 * len(self.visited), True  # Eq. 11
            else:
                event, part, reward = "hover", "pow", self.r_pow
        else:
            x, y = self.cell
            to = (x + DX[action], y + DY[action])
            if not (0 <= to[0] < self.width and 0 <= to[1] < self.height):
                event, part, reward = "out_of_field", "pow", self.r_pow
            elif to in self.blocked:
                event, part, reward = "collision", "col", self.r_col
                energy += p["beta"]
                self.collisions += 1
                terminated = p["terminate_on_collision"]
            else:
                self.cell = to
                k = self.poi_at.get(to)
                if k is not None and k not in self.visited:
                    event, part = "visit", "poi"
                    energy += p["alpha"]
                    n_lr = max(self.unvisited_low, p["nlr_floor"])  # Eq. 13, phi = 1
                    risk = self.risk[k]
                    reward = 2.0 * n_lr if risk == HIGH else float(n_lr) if risk == MODERATE else 0.5
                    if risk == LOW:
                        self.unvisited_low -= 1
                    self.visited.add(k)
                    self.visited_bits |= 1 << k
                else:
                    event, part, reward = "blind", "pow", self.r_pow
        self.steps += 1
        self.battery -= energy  # Eq. 6
        truncated = False
        if not terminated:
            if self.battery <= EMPTY_BATTERY:
                terminated = True
            elif p["max_steps"] is not None and self.steps >= p["max_steps"]:
                truncated = True
        return reward, terminated, truncated, event, part

    def step(self, action):
        x, y = self.cell
        reward, terminated, truncated, event, part = self.move(action)
        if self.cell != (x, y):
            self.obs[UAV, y, x] = 0
            self.obs[UAV, self.cell[1], self.cell[0]] = 1
        if event == "visit":
            self.obs[self.risk[self.poi_at[self.cell]], self.cell[1], self.cell[0]] = 0
        self.obs[BATTERY] = min(max(self.battery / self.p["CE"], 0.0), 1.0)
        return self.obs.copy(), reward, terminated, truncated, {"event": event, "reward_part": part}
