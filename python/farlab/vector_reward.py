"""The vector reward (SPEC section 12): a step's reward as its four parts of Eq. 10, (end, poi, col,
pow) in the order of farlab.REWARD_PARTS, whose sum is the scalar reward. A step earns in exactly
one part, so three of the four are 0. Its space follows MO-Gymnasium's `reward_space`: a Box whose
bounds are the least and most one step can earn in each part on the field."""

import numpy as np

from ._farlab import REWARD_PARTS
from .gymnasium_api import spaces

_PART_INDEX = {name: i for i, name in enumerate(REWARD_PARTS)}


def reward_kind(reward):
    """True for "vector", False for "scalar"; anything else is refused."""
    if reward == "vector":
        return True
    if reward == "scalar":
        return False
    raise ValueError(f"reward: expected 'scalar' or 'vector', got {reward!r}")


def reward_space(env):
    """The Box of one step's vector reward on `env`'s field, float64 as the scalar reward is."""
    low, high = env._reward_bounds
    return spaces.Box(np.array(low), np.array(high), (len(REWARD_PARTS),), np.float64, seed=env.seed)


def step_vector(reward, part):
    """One step's vector: `reward` in the place of its part (a name, as Env's info gives it)."""
    vector = np.zeros(len(REWARD_PARTS))
    vector[_PART_INDEX[part]] = reward
    return vector


def steps_vectors(rewards, parts):
    """n steps' vectors, (n, 4): each reward in the place of its part (indices, as VectorEnv's info gives them)."""
    vectors = np.zeros((len(rewards), len(REWARD_PARTS)))
    vectors[np.arange(len(rewards)), parts] = rewards
    return vectors
