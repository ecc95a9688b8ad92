"""farlab for Python: the fire-and-rescue UAV environment, its files and its planners (SPEC section 9).

    import farlab
    env = farlab.Env("field.json", seed=0)          # or a dict in the scenario format
    obs, info = env.reset()
    obs, reward, terminated, truncated, info = env.step(farlab.E)   # or env.step("E")

Observations are float32 arrays (planes, height, width): the planes of SPEC section 4 in the order
of farlab.PLANES, the last one the battery fraction in every cell. Actions are 0..4 = N, E, S, W, L,
or those letters, as trajectory files write them. With Gymnasium installed, Env is a gymnasium.Env
and the spaces are Gymnasium's; without it they are farlab.spaces' stand-ins with the same names
and methods. farlab.forecast(env) forecasts a spreading fire from the present (SPEC section 11), as
NumPy arrays. See docs/python.md.
"""

from ._farlab import ACTIONS, EVENTS, PLANES, REWARD_PARTS, FileError
from .env import Env
from .files import (check_trajectory, generate, presets, read_scenario, read_trajectory, replay, replay_fleet,
                    write_scenario, write_trajectory)
from .forecasts import forecast
from .gymnasium_api import spaces
from .imitation import imitation_batch
from .planners import Planner, planners
from .registration import register
from .vector_env import VectorEnv

N, E, S, W, L = range(5)

__all__ = ["ACTIONS", "EVENTS", "PLANES", "REWARD_PARTS", "FileError", "Planner", "check_trajectory", "forecast",
           "generate", "imitation_batch", "planners", "presets", "read_scenario", "read_trajectory", "register", "replay", "replay_fleet",
           "write_scenario",
           "write_trajectory", "Env", "VectorEnv", "spaces", "N", "E", "S", "W", "L"]
