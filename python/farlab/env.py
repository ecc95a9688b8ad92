"""farlab.Env: one UAV episode on a field, Gymnasium's way."""

import numpy as np

from . import _farlab
from ._farlab import PLANES
from .gymnasium_api import EnvBase, spaces
from .vector_reward import reward_kind, reward_space, step_vector


def observation_shape(env):
    """(planes, height, width) of an observation of `env`'s field; a fleet's (K, planes, height, width)."""
    shape = (len(PLANES), env.height, env.width)
    return shape if env.fleet_size == 1 else (env.fleet_size,) + shape


def action_space_of(env):
    """Discrete(5) for a lone UAV, MultiDiscrete([5] * K) for a fleet of K: an action per UAV."""
    if env.fleet_size == 1:
        return spaces.Discrete(5, seed=env.seed)
    return spaces.MultiDiscrete([5] * env.fleet_size, seed=env.seed)


def check_reward_kind(env, vector_reward):
    if vector_reward and env.fleet_size > 1:
        raise ValueError('reward="vector": a fleet\'s rewards are per UAV (info["uav_rewards"]), not in parts; '
                         'use reward="scalar"')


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
    (their sum) is the default.

    On a fleet's scenario (SPEC section 10: fleet=K, 1..8, over the scenario's own size) with K > 1 a step
    takes K actions, an
    int array of shape (K,) (action_space is MultiDiscrete([5] * K); a done UAV's entry is read by no one),
    the observation is each UAV's, (K, planes, height, width), the reward the fleet's (the sum), and info
    adds "uav_rewards" (K,) and "uav_done" (K,); "event" and "reward_part" are lists of K (None for a UAV
    that did not fly). docs/python.md maps this onto PettingZoo's parallel API."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": 4}

    def __init__(self, scenario, seed=0, render_mode=None, render_size=(512, 512), reward="scalar", fleet=None):
        self._vector_reward = reward_kind(reward)
        _farlab.Env.__init__(self, scenario, seed, render_mode, render_size, fleet)
        check_reward_kind(self, self._vector_reward)
        if self._vector_reward:
            self.reward_space = reward_space(self)
        self.observation_space = spaces.Box(0.0, 1.0, observation_shape(self), np.float32, seed=self.seed)
        self.action_space = action_space_of(self)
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
