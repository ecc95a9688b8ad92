"""farlab.VectorEnv: n episodes stepped together in one call in C++, with Gymnasium's vector API."""

import numpy as np

from . import _farlab
from .env import EpisodeQueries, action_space_of, check_reward_kind, observation_shape
from .gymnasium_api import spaces
from .vector_reward import reward_kind, reward_space, steps_vectors


class _Slot(_farlab.VectorEnvSlot, EpisodeQueries):
    """One of a VectorEnv's environments, as call() and get_attr() reach it: what an Env tells of its
    episode (its episode so far, which an autoreset restarts)."""


_SLOT_ATTRIBUTES = ", ".join(sorted(name for name in dir(_Slot) if not name.startswith("_")))


class VectorEnv(_farlab.VectorEnv):
    """n copies of an Env stepped in one call in C++: step(actions) with n actions (ints or letters, as
    Env.step takes them) returns arrays of n observations, rewards, terminated and truncated flags, and
    info arrays. An episode that ends is reset at once (Gymnasium's same-step autoreset): its row holds
    the new episode's first observation, info["final_obs"] the last one where info["_final_obs"] is true.

    With copy=True (Gymnasium's default) every call returns new arrays; with copy=False it returns the
    same read-only arrays each time, overwritten by the next call (fastest: copy what you keep).

    With reward="vector" the rewards are (n, 4): each step's four parts (end, poi, col, pow), as
    Env's reward="vector" gives them, a new array every call; single_reward_space describes a row.

    On a fleet's scenario (SPEC section 10: fleet=K, as Env's, with K > 1) each environment is a fleet's: step takes (n, K)
    actions, the observations are (n, K, planes, height, width), the rewards each fleet's (n,), and info adds
    "uav_rewards" and "uav_done" (n, K); "event" and "reward_part" are (n, K) codes, -1 for a UAV that did
    not fly."""

    metadata = {"autoreset_mode": "same_step", "render_modes": ["rgb_array"], "render_fps": 4}

    def __init__(self, scenario, n, seed=0, copy=True, render_mode=None, render_size=(512, 512), reward="scalar",
                 fleet=None):
        self._vector_reward = reward_kind(reward)
        _farlab.VectorEnv.__init__(self, scenario, n, seed, copy, render_mode, render_size, fleet)
        check_reward_kind(self, self._vector_reward)
        if self._vector_reward:
            self.single_reward_space = reward_space(self)
        shape = observation_shape(self)
        self.single_observation_space = spaces.Box(0.0, 1.0, shape, np.float32, seed=self.seed)
        self.single_action_space = action_space_of(self)
        self.observation_space = spaces.Box(0.0, 1.0, (self.num_envs,) + shape, np.float32, seed=self.seed)
        per_uav = [5] * self.fleet_size
        self.action_space = spaces.MultiDiscrete([per_uav if self.fleet_size > 1 else 5] * self.num_envs,
                                                 seed=self.seed)

    def reset(self, *, seed=None, options=None):
        """Starts n new episodes; `seed` replaces the environment's seed. `options` is not used."""
        if options is not None and not isinstance(options, dict):
            raise TypeError(f"options: expected a dict or None, got {type(options).__name__}")
        return self._reset(seed)

    def step(self, actions):
        """Steps every episode with its action, resetting those that end: (observations, rewards, terminated,
        truncated, info). `actions`: n actions, an integer array of shape (n,), a list, or a str of letters; on a
        fleet's scenario an int array of shape (n, K)."""
        if not self._vector_reward:
            return self._step(actions)
        observations, rewards, terminated, truncated, info = self._step(actions)
        return observations, steps_vectors(rewards, info["reward_part"]), terminated, truncated, info

    def metrics(self):
        """Per slot, the metrics of the last episode that ended there, or None before the first."""
        return self._metrics()

    def call(self, name, *args, **kwargs):
        """Gymnasium's VectorEnv.call: each environment's attribute `name`, called with args and kwargs
        where it is a method, as a tuple of n results (e.g. call("metrics"): each episode's so far)."""
        if not isinstance(name, str):
            raise TypeError(f"name: expected a str, got {type(name).__name__}")
        if name.startswith("_") or not hasattr(_Slot, name):
            raise AttributeError(f"name: a VectorEnv's environments have no attribute {name!r} ({_SLOT_ATTRIBUTES})")
        results = []
        for i in range(self.num_envs):
            value = getattr(_Slot(self, i), name)
            results.append(value(*args, **kwargs) if callable(value) else value)
        return tuple(results)

    def get_attr(self, name):
        """Gymnasium's VectorEnv.get_attr: each environment's attribute `name`, as a tuple of n values."""
        return self.call(name)

    def render(self):
        """Each environment's render(): a tuple of n frames with render_mode="rgb_array", of n Nones without."""
        return self.call("render")

    def close(self):
        pass
