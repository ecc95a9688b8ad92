"""farlab's environment for gymnasium.make."""

from .gymnasium_api import gymnasium

ENV_ID = "farlab/Env-v0"


def register():
    """Registers farlab.Env with Gymnasium as "farlab/Env-v0", so that gymnasium.make("farlab/Env-v0",
    scenario=...) makes one (its arguments as Env's); returns the ids. ImportError without Gymnasium."""
    if gymnasium is None:
        raise ImportError("register: Gymnasium is not installed; farlab.Env and farlab.VectorEnv work without it",
                          name="gymnasium")
    if ENV_ID not in gymnasium.registry:  # a second call changes nothing (Gymnasium would warn)
        gymnasium.register(id=ENV_ID, entry_point="farlab:Env")
    return (ENV_ID,)
