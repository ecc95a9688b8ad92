"""farlab.Env: one UAV episode on a field, Gymnasium's way."""

import numpy as np

from . import _farlab
from ._farlab import PLANES
from .gymnasium_api import EnvBase, spaces
from .vector_reward import reward_kind, reward_space, step_vector


def observation_shape(env):
    """(planes, height, width) of an observation of `env`'s field."""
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


class EpisodeQueries:
    """The methods of an Env that each of a VectorEnv's environments has too (VectorEnv.call reaches
    them); the properties they share (cell, visited, steps, battery, done, actions, observation, width,
    height, poi_count, fire_seed, render_mode, render_size) are the C++ side's."""

    def metrics(self):
        """The metrics of the episode so far (SPEC section 3, and 7 on a dynamic field), by name."""
        return self._metrics()

    def trajectory(self, planner="python"):
        """The episode so far as a trajectory file holds it (farlab.write_trajectory writes it)."""
        return self._trajectory(planner)

    def render(self):
        """With render_mode="rgb_array", the episode so far as farlab-headless render draws it: uint8
        (height, width, 3). Without a render mode None, as Gymnasium's environments return."""
        return self._render()


class Env(_farlab.Env, EpisodeQueries, EnvBase):
    """One UAV episode on a field, Gymnasium's way: reset() -> (obs, info), step(action) ->
    (obs, reward, terminated, truncated, info); metrics(), trajectory(), render().

    With reward="vector" the reward of a step is its four parts (end, poi, col, pow) as a NumPy
    vector, described by reward_space, as MO-Gymnasium's environments give it; the scalar reward
    (their sum) is the default."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": 4}

    def __init__(self, scenario, seed=0, render_mode=None, render_size=(512, 512), reward="scalar"):
        self._vector_reward = reward_kind(reward)
        _farlab.Env.__init__(self, scenario, seed, render_mode, render_size)
        if self._vector_reward:
            self.reward_space = reward_space(self)
        self.observation_space = spaces.Box(0.0, 1.0, observation_shape(self), np.float32, seed=self.seed)
        self.action_space = spaces.Discrete(5, seed=self.seed)
        # np_random too is seeded from the start, as the spaces are, so that an environment is a function
        # of its arguments (Gymnasium seeds it on reset(seed=...) only, as reset below does too).
        EnvBase.reset(self, seed=self.seed)

    def reset(self, *, seed=None, options=None):
        """Starts a new episode from the base; `seed` replaces the environment's seed and seeds np_random
        (the static fields of the paper hold nothing random: the same start every time). On a field whose
        fire spreads, options={"fire_seed": k} flies realisation k of its fire (SPEC section 7) for this
        episode, as farlab-headless evaluate --realisations does; without it the scenario's own fire."""
        result = self._reset(seed, _fire_seed_option(options))
        if seed is not None:
            EnvBase.reset(self, seed=self.seed)  # seeds np_random, as Gymnasium asks
        return result

    def step(self, action):
        """Flies one step: (observation, reward, terminated, truncated, info), info holding the step's event
        and reward part. `action` is an int 0..4 (farlab.N, E, S, W, L) or its letter in trajectory files,
        "N", "E", "S", "W" or "L". With reward="vector" the reward is the step's four parts."""
        if not self._vector_reward:
            return self._step(action)
        observation, reward, terminated, truncated, info = self._step(action)
        return observation, step_vector(reward, info["reward_part"]), terminated, truncated, info

    def close(self):
        pass

    @property
    def unwrapped(self):
        return self
