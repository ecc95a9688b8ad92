"""Shared fixtures: scenarios, the plain-Python environment, and farlab-headless for comparisons."""

import os
import pathlib
import subprocess
import sys

import pytest

import farlab

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "python" / "bench"))
sys.path.insert(0, str(ROOT / "examples"))


def headless_path():
    """farlab-headless: $FARLAB_HEADLESS (ctest sets it), else the build folder's."""
    path = os.environ.get("FARLAB_HEADLESS") or str(ROOT / "build" / "headless" / "farlab-headless")
    return path if os.access(path, os.X_OK) else None


@pytest.fixture
def headless():
    path = headless_path()
    if path is None:
        pytest.skip("farlab-headless not built (set FARLAB_HEADLESS to its path)")

    def run(*args):
        return subprocess.run([path, *map(str, args)], capture_output=True, text=True, timeout=300)

    return run


@pytest.fixture
def small():
    """5x5, three PoIs, two fires, one obstacle."""
    return farlab.generate(size=(5, 5), pois=3, fires=2, obstacles=1, seed=1)


@pytest.fixture
def forest8():
    return farlab.generate(preset="forest8", pois=16, seed=3)


def fly(env, actions):
    """Steps env through actions until the episode ends: its observations (the first before any step),
    cells, rewards, events and reward parts."""
    observations, cells, rewards, events, parts = [env.observation], [env.cell], [], [], []
    for a in actions:
        obs, reward, terminated, truncated, info = env.step(a)
        observations.append(obs)
        cells.append(env.cell)
        rewards.append(reward)
        events.append(info["event"])
        parts.append(info["reward_part"])
        if terminated or truncated:
            break
    return observations, cells, rewards, events, parts


def scenario_variants():
    """Fields that reach every rule: a Table IV field, a non-square one with a step cap, one that
    ends on collision with nlr_floor raised, and one whose battery lasts a few steps."""
    capped = farlab.generate(size=(7, 4), pois=5, fires=3, obstacles=2, seed=2)
    capped["params"]["max_steps"] = 25
    harsh = farlab.generate(size=(6, 6), pois=6, fires=5, obstacles=3, seed=4)
    harsh["params"].update(terminate_on_collision=True, nlr_floor=2)
    short = farlab.generate(size=(4, 5), pois=3, fires=1, obstacles=1, seed=5)
    short["params"]["CE"] = 0.5
    return {"forest8": farlab.generate(preset="forest8", pois=16, seed=3), "capped": capped, "harsh": harsh,
            "short": short}


def with_dynamics(scenario, **dynamics):
    """The scenario with spreading fire (SPEC section 7): `dynamics` over SPEC's defaults."""
    dynamic = dict(scenario, format="farlab-scenario/2")
    dynamic["dynamics"] = dict({"every": 10, "p_burn": 0.2, "wind_to": "E", "wind_speed": 0.0, "seed": 0,
                                "flee": False}, **dynamics)
    return dynamic


def dynamic_variants():
    """Dynamic fields that reach every rule of section 7: fire ticking often without wind, with wind,
    with fleeing PoIs (also under a step cap and ending on collision), on a Table IV field and small ones."""
    forest8 = farlab.generate(preset="forest8", pois=16, seed=3)
    small = farlab.generate(size=(7, 6), pois=6, fires=2, obstacles=2, seed=2)
    harsh = farlab.generate(size=(6, 6), pois=6, fires=3, obstacles=2, seed=4)
    harsh["params"].update(terminate_on_collision=True, max_steps=60)
    return {
        "spread": with_dynamics(forest8, every=3, p_burn=0.25),
        "wind": with_dynamics(small, every=2, p_burn=0.15, wind_to="NE", wind_speed=6.0),
        "flee": with_dynamics(forest8, every=2, p_burn=0.2, flee=True),
        "flee_wind_harsh": with_dynamics(harsh, every=1, p_burn=0.3, wind_to="W", wind_speed=3.0, flee=True),
    }
