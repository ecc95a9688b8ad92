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
        import importlib
        from . import spaces
        class Env:
            reset_seeds = []
            def reset(self, *, seed=None, options=None):
                Env.reset_seeds.append(seed)
        registry = {}
        def register(id, entry_point, **kwargs):
            assert id not in registry, f"{id} registered twice"
            registry[id] = entry_point
        def make(id, **kwargs):
            module, name = registry[id].split(":")
            return getattr(importlib.import_module(module), name)(**kwargs)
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


def run_with_fake_gymnasium(tmp_path, script):
    """Runs `script` in a child interpreter where `import gymnasium` finds the stand-in above (farlab
    chooses between Gymnasium and its own stand-ins once, when it is imported)."""
    for name, text in FAKE_GYMNASIUM.items():
        (tmp_path / name).parent.mkdir(exist_ok=True)
        (tmp_path / name).write_text(textwrap.dedent(text))
    script = f"import sys\nsys.path.insert(0, {str(tmp_path)!r})\n" + textwrap.dedent(script)
    result = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=60)
    assert result.returncode == 0, result.stderr
    assert result.stdout.strip() == "ok"


def test_with_gymnasium_importable_env_is_a_gymnasium_env_with_its_spaces(tmp_path, small):
    run_with_fake_gymnasium(tmp_path, f"""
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


def test_with_gymnasium_register_makes_env_an_id_for_gymnasium_make(tmp_path, small):
    run_with_fake_gymnasium(tmp_path, f"""
        import gymnasium, farlab
        assert farlab.register() == ("farlab/Env-v0",)
        assert farlab.register() == ("farlab/Env-v0",)  # a second call registers nothing twice
        env = gymnasium.make("farlab/Env-v0", scenario={small!r}, seed=3, render_mode="rgb_array")
        assert type(env) is farlab.Env and env.seed == 3 and env.render_mode == "rgb_array"
        print("ok")
    """)


@pytest.mark.skipif(gymnasium is not None, reason="Gymnasium is installed")
def test_without_gymnasium_register_says_so_in_one_line():
    with pytest.raises(ImportError, match=r"^register: Gymnasium is not installed; farlab.Env and farlab.VectorEnv "
                                          r"work without it$"):
        farlab.register()


def test_np_random_is_a_generator_seeded_as_gymnasium_seeds_it(small):
    """Gymnasium's Env.reset(seed=s) makes np_random the generator of seeding.np_random(s), that is
    numpy.random.default_rng(s); farlab's stand-in does the same, and seeds it with the constructor's seed
    before any reset."""
    def draws(rng):
        return rng.integers(0, 2**32, 6).tolist()

    env = farlab.Env(small, seed=3)
    assert isinstance(env.np_random, np.random.Generator)
    assert draws(env.np_random) == draws(np.random.default_rng(3))
    env.reset(seed=5)
    expected = np.random.default_rng(5)
    assert draws(env.np_random) == draws(expected)
    env.reset()  # without a seed np_random goes on
    assert draws(env.np_random) == draws(expected)
    env.reset(seed=5)
    assert draws(env.np_random) == draws(np.random.default_rng(5))


def test_render_without_a_render_mode_is_none(small):
    env = farlab.Env(small)
    env.step("E")
    assert env.render_mode is None and env.render() is None
    vector = farlab.VectorEnv(small, 2)
    assert vector.render_mode is None and vector.render() == (None, None)


def test_vector_env_call_get_attr_and_render_reach_each_environment(small):
    """call, get_attr and render as Gymnasium's vector environments have them, each environment answering
    as an Env flying the same actions does (autoreset included)."""
    n = 3
    vector = farlab.VectorEnv(small, n, render_mode="rgb_array", render_size=(96, 64))
    envs = [farlab.Env(small, render_mode="rgb_array", render_size=(96, 64)) for _ in range(n)]
    rng = np.random.default_rng(12)
    for _ in range(40):
        actions = rng.integers(0, 5, n)
        vector.step(actions)
        for env, a in zip(envs, actions):
            if env.step(int(a))[2:4] != (False, False):
                env.reset()
        assert vector.call("metrics") == tuple(env.metrics() for env in envs)
        assert vector.get_attr("cell") == tuple(env.cell for env in envs)
    assert vector.get_attr("actions") == tuple(env.actions for env in envs)
    assert vector.call("trajectory", planner="mine") == tuple(env.trajectory(planner="mine") for env in envs)
    assert all(np.array_equal(a, env.observation) for a, env in zip(vector.get_attr("observation"), envs))
    assert vector.get_attr("render_mode") == ("rgb_array",) * n
    frames = vector.render()
    assert len(frames) == n and all(np.array_equal(f, env.render()) for f, env in zip(frames, envs))
    assert frames[0].shape == (64, 96, 3)
    for name in ("nosuch", "_metrics"):
        with pytest.raises(AttributeError, match=rf"^name: a VectorEnv's environments have no attribute '{name}' "):
            vector.call(name)
    with pytest.raises(TypeError, match="^name: expected a str, got int$"):
        vector.get_attr(3)


def test_env_steps_like_gymnasium_documents(small):
    env = farlab.Env(small, render_mode="rgb_array")
    obs, info = env.reset(seed=1)
    result = env.step(np.int64(2))
    assert len(result) == 5
    obs, reward, terminated, truncated, info = result
    assert isinstance(reward, float) and isinstance(terminated, bool) and isinstance(truncated, bool)
    assert isinstance(info, dict) and set(info) == {"event", "reward_part"}
    assert env.metadata["render_modes"] == ["rgb_array"] and env.render().ndim == 3
