"""Gymnasium's Env base class and spaces when Gymnasium is installed; without it, stand-ins with
Gymnasium's names and behaviour (farlab.spaces, and EnvBase's seeding), so that code written
against Gymnasium runs either way."""

import numpy as np

__all__ = ["EnvBase", "gymnasium", "spaces"]

try:
    import gymnasium
    from gymnasium import spaces

    EnvBase = gymnasium.Env
except ImportError:
    gymnasium = None
    from . import spaces

    class EnvBase:
        """What farlab.Env takes from gymnasium.Env: reset(seed=s) makes np_random a NumPy Generator
        seeded with s, the generator Gymnasium's own seeding (seeding.np_random(s)) makes."""

        def reset(self, *, seed=None, options=None):
            if seed is not None:
                self.np_random = np.random.default_rng(seed)
