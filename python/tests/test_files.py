"""Scenario and trajectory files, generation and presets, beside farlab-headless."""

import json

import pytest

import farlab


def test_scenario_round_trip(tmp_path, forest8):
    path = tmp_path / "field.json"
    farlab.write_scenario(path, forest8)
    assert farlab.read_scenario(path) == forest8
    assert farlab.read_scenario(str(path)) == forest8
    assert farlab.Env(path).metrics() == farlab.Env(forest8).metrics()


def test_partial_params_take_their_defaults():
    partial = {"format": "farlab-scenario/1", "name": "p", "width": 3, "height": 2, "base": [0, 0], "fires": [],
               "obstacles": [], "pois": [[2, 1]], "params": {"CE": 4.0}}
    env = farlab.Env(partial)
    _, reward, *_ = env.step(farlab.W)
    assert reward == -0.15 / 6 and env.battery == 4.0 - 0.055
    assert env.trajectory()["scenario"]["params"]["G"] == 4.0


def test_trajectory_round_trip(tmp_path, small):
    env = farlab.Env(small)
    for a in (farlab.E, farlab.S, farlab.W, farlab.N, farlab.L):
        env.step(a)
    trajectory = env.trajectory(planner="mine")
    assert trajectory["format"] == "farlab-trajectory/1" and trajectory["planner"] == "mine"
    assert trajectory["actions"] == ["E", "S", "W", "N", "L"]
    assert trajectory["scenario"] == small
    path = tmp_path / "t.json"
    farlab.write_trajectory(path, trajectory)
    assert farlab.read_trajectory(path) == trajectory
    assert farlab.check_trajectory(trajectory) == []


def test_generate_matches_farlab_headless_generate(headless):
    for flags, kwargs in (
        (["--preset", "forest8", "--pois", "16", "--seed", "7"], dict(preset="forest8", pois=16, seed=7)),
        (["--preset", "forest12", "--pois", "32", "--seed", "2"], dict(preset="forest12", pois=32, seed=2)),
        (["--size", "10x7", "--pois", "5", "--fires", "3", "--obstacles", "2", "--seed", "1"],
         dict(size=(10, 7), pois=5, fires=3, obstacles=2, seed=1)),
    ):
        result = headless("generate", *flags)
        assert result.returncode == 0, result.stderr
        assert farlab.generate(**kwargs) == json.loads(result.stdout)


def test_generate_draws_spreading_fire_as_farlab_headless_generate_does(headless):
    for flags, kwargs in (
        (["--preset", "forest8", "--pois", "16", "--seed", "3", "--every", "5", "--p-burn", "0.3", "--wind-to", "SE",
          "--wind-speed", "5"], dict(preset="forest8", pois=16, seed=3, every=5, p_burn=0.3, wind_to="SE",
                                     wind_speed=5)),
        (["--size", "6x5", "--pois", "3", "--fires", "2", "--seed", "4", "--dynamic", "--fire-seed", "9", "--flee"],
         dict(size=(6, 5), pois=3, fires=2, seed=4, dynamic=True, fire_seed=9, flee=True)),
    ):
        result = headless("generate", *flags)
        assert result.returncode == 0, result.stderr
        assert farlab.generate(**kwargs) == json.loads(result.stdout)
    spreading = farlab.generate(preset="forest8", seed=3, every=4)["dynamics"]
    assert (spreading["every"], spreading["seed"], spreading["flee"]) == (4, 3, False)  # fire seed: the seed
    assert "dynamics" not in farlab.generate(preset="forest8", seed=3)


def test_generate_is_a_pure_function_of_its_arguments():
    a = farlab.generate(preset="forest10", pois=16, seed=11)
    assert a == farlab.generate(preset="forest10", pois=16, seed=11)
    assert a != farlab.generate(preset="forest10", pois=16, seed=12)
    assert a["name"] == "forest10-16-8-4-s11"
    assert (len(a["pois"]), len(a["fires"]), len(a["obstacles"])) == (16, 8, 4)
    assert farlab.generate(preset="forest8", seed=1, name="mine")["name"] == "mine"


def test_presets_are_table_iv():
    assert farlab.presets() == {
        "forest8": {"side": 8, "configurations": [(16, 8, 4), (8, 4, 2), (4, 2, 0)]},
        "forest10": {"side": 10, "configurations": [(32, 16, 8), (16, 8, 4), (8, 4, 0)]},
        "forest12": {"side": 12, "configurations": [(64, 32, 16), (32, 16, 8), (16, 8, 0)]},
    }


@pytest.mark.parametrize("kwargs, message", [
    (dict(), "give preset=NAME or size=(WIDTH, HEIGHT)"),
    (dict(preset="forest9"), "preset=forest9: unknown preset (forest8, forest10 or forest12)"),
    (dict(preset="forest8", pois=5), "pois=5: forest8 has configurations with 16, 8, 4 PoIs"),
    (dict(preset="forest8", fires=2), "preset sets the size, fires and obstacles: drop size, fires and obstacles"),
    (dict(size=(5, 5)), "size needs pois"),
    (dict(preset="forest8", p_burn=1.5), "p_burn: must be a number from 0 to 1"),
    (dict(preset="forest8", every=0), "every: must be at least 1"),
    (dict(preset="forest8", wind_to="up"), "wind_to: must be N, NE, E, SE, S, SW, W or NW"),
    (dict(preset="forest8", wind_speed=-1), "wind_speed: must not be negative"),
])
def test_generate_rejects_bad_arguments(kwargs, message):
    with pytest.raises(ValueError) as error:
        farlab.generate(**kwargs)
    assert str(error.value) == message


def test_generate_rejects_what_farlab_headless_generate_rejects(headless):
    # The same message where the field is refused; a bad number the command line names by its flag.
    for flags, kwargs, flag_says in (
        (["--size", "3x3", "--pois", "20"], dict(size=(3, 3), pois=20), None),
        (["--size", "80x4", "--pois", "1"], dict(size=(80, 4), pois=1),
         "--size 80x4: the width must be an integer from 2 to 64"),
        (["--size", "4x4", "--pois", "2", "--fires", "-1"], dict(size=(4, 4), pois=2, fires=-1),
         "--fires: must be an integer from 0 to 4096"),
    ):
        result = headless("generate", *flags)
        assert result.returncode == 2
        with pytest.raises(ValueError) as error:
            farlab.generate(**kwargs)
        assert result.stderr.strip() == f"farlab-headless: {flag_says or error.value}"
