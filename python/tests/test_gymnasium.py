"""Gymnasium: the real checker when Gymnasium is installed, and farlab's choice of spaces with a
stand-in Gymnasium module (Debian does not package Gymnasium, so CI has only the stand-in)."""

import subprocess
import sys
import textwrap

import numpy as np
import pytest

import farlab

try:
    import gymnasium
except ImportError:
    gymnasium = None


@pytest.mark.skipif(gymnasium is None, reason="Gymnasium is not installed (Debian does not package it)")
def test_gymnasiums_own_environment_checker_passes(small):
    from gymnasium.utils.env_checker import check_env
    env = farlab.Env(small, render_mode="rgb_array")
    assert isinstance(env, gymnasium.Env)
    assert isinstance(env.observation_space, gymnasium.spaces.Box)
    check_env(env, skip_render_check=False)


@pytest.mark.skipif(gymnasium is not None, reason="Gymnasium is installed: its own spaces are used")
def test_without_gymnasium_the_spaces_are_farlabs_stand_ins(small):
    env = farlab.Env(small, seed=3)
    assert isinstance(env.observation_space, farlab.spaces.Box)
    assert isinstance(env.action_space, farlab.spaces.Discrete)
    obs, _ = env.reset(seed=3)
    assert obs in env.observation_space and env.observation_space.sample() in env.observation_space
    assert obs.shape == env.observation_space.shape and obs.dtype == env.observation_space.dtype
    assert 4 in env.action_space and 5 not in env.action_space and True not in env.action_space
    assert env.unwrapped is env


FAKE_GYMNASIUM = {
    "gymnasium/__init__.py": """
        from . import spaces
        class Env:
            reset_seeds = []
            def reset(self, *, seed=None, options=None):
                Env.reset_seeds.append(seed)
    """,
    "gymnasium/spaces.py": """
        class Space:
            def __init__(self, *args, **kwargs):
                self.args, self.kwargs = args, kwargs
        class Box(Space): pass
        class Discrete(Space): pass
        class MultiDiscrete(Space): pass
    """,
}


def test_with_gymnasium_importable_env_is_a_gymnasium_env_with_its_spaces(tmp_path, small):
    for name, text in FAKE_GYMNASIUM.items():
        (tmp_path / name).parent.mkdir(exist_ok=True)
        (tmp_path / name).write_text(textwrap.dedent(text))
    script = textwrap.dedent(f"""
        import sys
        sys.path.insert(0, {str(tmp_path)!r})
        import gymnasium, numpy as np, farlab
        env = farlab.Env({small!r}, seed=7)
        assert isinstance(env, gymnasium.Env)
        assert type(env.observation_space) is gymnasium.spaces.Box
        assert env.observation_space.args == (0.0, 1.0, (8, 5, 5), np.float32)
        assert env.observation_space.kwargs == {{"seed": 7}}
        assert type(env.action_space) is gymnasium.spaces.Discrete and env.action_space.args == (5,)
        obs, info = env.reset(seed=11)
        assert gymnasium.Env.reset_seeds == [7, 11] and env.seed == 11  # np_random seeded at the start too
        assert env.step(1)[4]["event"] in farlab.EVENTS
        vector = farlab.VectorEnv({small!r}, 3)
        assert type(vector.action_space) is gymnasium.spaces.MultiDiscrete
        print("ok")
    """)
    result = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=60)
    assert result.returncode == 0, result.stderr
    assert result.stdout.strip() == "ok"


def test_env_steps_like_gymnasium_documents(small):
    env = farlab.Env(small, render_mode="rgb_array")
    obs, info = env.reset(seed=1)
    result = env.step(np.int64(2))
    assert len(result) == 5
    obs, reward, terminated, truncated, info = result
    assert isinstance(reward, float) and isinstance(terminated, bool) and isinstance(truncated, bool)
    assert isinstance(info, dict) and set(info) == {"event", "reward_part"}
    assert env.metadata["render_modes"] == ["rgb_array"] and env.render().ndim == 3
