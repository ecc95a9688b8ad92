"""farlab for Python: the fire-and-rescue UAV environment, its files and its planners (SPEC section 9).

    import farlab
    env = farlab.Env("field.json", seed=0)          # or a dict in the scenario format
    obs, info = env.reset()
    obs, reward, terminated, truncated, info = env.step(farlab.E)

Observations are float32 arrays (planes, height, width): the planes of SPEC section 4 in the order
of farlab.PLANES, the last one the battery fraction in every cell. Actions are 0..4 = N, E, S, W, L.
With Gymnasium installed, Env is a gymnasium.Env and the spaces are Gymnasium's; without it they
are farlab.spaces' stand-ins with the same names and methods. See docs/python.md.
"""

import numpy as np

from . import _farlab
from ._farlab import (ACTIONS, EVENTS, PLANES, REWARD_PARTS, FileError, Planner, check_trajectory, generate,
                      planners, presets, read_scenario, read_trajectory, replay, write_scenario, write_trajectory)

try:
    import gymnasium
    from gymnasium import spaces
except ImportError:
    gymnasium = None
    from . import spaces

N, E, S, W, L = range(5)

__all__ = ["ACTIONS", "EVENTS", "PLANES", "REWARD_PARTS", "FileError", "Planner", "check_trajectory", "generate",
           "planners", "presets", "read_scenario", "read_trajectory", "replay", "write_scenario",
           "write_trajectory", "Env", "VectorEnv", "spaces", "N", "E", "S", "W", "L"]


def _observation_shape(env):
    return (len(PLANES), env.height, env.width)


def _fire_seed_option(options):
    if options is None:
        return None
    if not isinstance(options, dict):
        raise TypeError(f"options: expected a dict or None, got {type(options).__name__}")
    unknown = sorted(str(k) for k in options if k != "fire_seed")
    if unknown:
        raise ValueError(f"options: unknown key {unknown[0]!r} (the one option is 'fire_seed')")
    return options.get("fire_seed")


class Env(_farlab.Env, gymnasium.Env if gymnasium is not None else object):
    """One UAV episode on a field, Gymnasium's way: reset() -> (obs, info), step(action) ->
    (obs, reward, terminated, truncated, info); metrics(), trajectory(), render()."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": 4}

    def __init__(self, scenario, seed=0, render_mode=None, render_size=(512, 512)):
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode: {render_mode!r} is not a render mode (None or 'rgb_array')")
        width, height = render_size
        _farlab.Env.__init__(self, scenario, seed, width, height)
        self.render_mode = render_mode
        self.observation_space = spaces.Box(0.0, 1.0, _observation_shape(self), np.float32, seed=seed)
        self.action_space = spaces.Discrete(5, seed=seed)

    def reset(self, *, seed=None, options=None):
        """Starts a new episode from the base; `seed` replaces the environment's seed (the static fields
        of the paper hold nothing random: the same start every time). On a field whose fire spreads,
        options={"fire_seed": k} flies realisation k of its fire (SPEC section 7) for this episode, as
        farlab-headless evaluate --realisations does; without it the scenario's own fire."""
        fire_seed = _fire_seed_option(options)
        if gymnasium is not None:
            gymnasium.Env.reset(self, seed=seed)  # seeds self.np_random, as Gymnasium asks
        return self._reset(seed, fire_seed)

    def close(self):
        pass

    @property
    def unwrapped(self):
        return self


class VectorEnv(_farlab.VectorEnv):
    """n copies of an Env stepped in one call in C++: step(actions) with an integer array of shape (n,)
    returns arrays of n observations, rewards, terminated and truncated flags, and info arrays. An episode
    that ends is reset at once (Gymnasium's same-step autoreset): its row holds the new episode's first
    observation, info["final_obs"] the last one where info["_final_obs"] is true.

    With copy=True (Gymnasium's default) every call returns new arrays; with copy=False it returns the
    same read-only arrays each time, overwritten by the next call (fastest: copy what you keep)."""

    metadata = {"autoreset_mode": "same_step"}

    def __init__(self, scenario, n, seed=0, copy=True):
        _farlab.VectorEnv.__init__(self, scenario, n, seed, copy)
        shape = _observation_shape(self)
        self.single_observation_space = spaces.Box(0.0, 1.0, shape, np.float32, seed=seed)
        self.single_action_space = spaces.Discrete(5, seed=seed)
        self.observation_space = spaces.Box(0.0, 1.0, (n,) + shape, np.float32, seed=seed)
        self.action_space = spaces.MultiDiscrete([5] * n, seed=seed)

    def reset(self, *, seed=None, options=None):
        """Starts n new episodes; `seed` replaces the environment's seed. `options` is not used."""
        return self._reset(seed)

    def close(self):
        pass
