"""farlab.forecast against farlab-headless forecast (SPEC section 11): the same numbers, as arrays,
from a scenario's start and from an Env's present."""

import json

import numpy as np
import pytest

import farlab
from conftest import with_dynamics


@pytest.fixture
def spreading():
    """8x8, eight PoIs, every 2 steps, p_burn 0.5, wind to the SE: the members disagree."""
    return with_dynamics(farlab.generate(preset="forest8", pois=8, seed=3), every=2, p_burn=0.5, wind_to="SE",
                         wind_speed=5.0, seed=4)


def headless_forecast(headless, tmp_path, args):
    out = tmp_path / "forecast.json"
    r = headless("forecast", *args, "-o", out)
    assert r.returncode == 0, r.stderr
    return json.loads(out.read_text())


def expect_same_as_file(got, file):
    assert got["ticks"].tolist() == file["ticks"]
    np.testing.assert_array_equal(got["p_burning"], np.array(file["p_burning"]))
    assert got["pois"].tolist() == [p["index"] for p in file["pois"]]
    lost = np.array([p["p_lost"] for p in file["pois"]]).reshape(got["p_lost"].shape)
    np.testing.assert_array_equal(got["p_lost"], lost)
    for key in ("from_step", "from_tick", "members", "forecast_seed"):
        assert got[key] == file[key], key


def test_the_forecast_of_a_scenarios_start_is_the_files(spreading, headless, tmp_path):
    path = tmp_path / "field.json"
    farlab.write_scenario(path, spreading)
    got = farlab.forecast(spreading, members=300, ticks=6, seed=2)
    expect_same_as_file(got, headless_forecast(headless, tmp_path, ["--scenario", path, "--members", 300, "--ticks", 6,
                                                                    "--seed", 2]))
    assert got["p_burning"].shape == (6, 8, 8) and got["p_burning"].dtype == np.float64
    assert got["p_lost"].shape == (8, 6)
    # A path gives the same as the dict.
    np.testing.assert_array_equal(farlab.forecast(path, members=300, ticks=6, seed=2)["p_burning"], got["p_burning"])


def test_the_forecast_of_an_env_is_that_of_its_present(spreading, headless, tmp_path):
    env = farlab.Env(spreading)
    for action in "EEESSSE":
        env.step(action)
    got = farlab.forecast(env, members=200, ticks=5, seed=7)
    trajectory = tmp_path / "t.json"
    farlab.write_trajectory(trajectory, env.trajectory())
    expect_same_as_file(got, headless_forecast(headless, tmp_path, ["--trajectory", trajectory, "--members", 200,
                                                                    "--ticks", 5, "--seed", 7]))
    assert got["from_step"] == 7 and got["from_tick"] == 3
    assert got["ticks"].tolist() == [4, 5, 6, 7, 8]


def test_the_forecast_knows_nothing_of_the_realisation_flown(spreading):
    """At the start two realisations of one field have the same present, hence the same forecast."""
    env = farlab.Env(spreading)
    env.reset(options={"fire_seed": 99})
    np.testing.assert_array_equal(farlab.forecast(env, members=100, ticks=4)["p_burning"],
                                  farlab.forecast(spreading, members=100, ticks=4)["p_burning"])


def test_the_shares_say_what_section_11_says(spreading):
    got = farlab.forecast(spreading, members=400, ticks=10)
    p = got["p_burning"]
    assert ((0 <= p) & (p <= 1)).all()
    assert (np.diff(p, axis=0) >= 0).all(), "the fire never goes out"
    for x, y in spreading["fires"]:
        assert (p[:, y, x] == 1).all()
    for x, y in spreading["obstacles"] + [spreading["base"]]:
        assert (p[:, y, x] == 0).all()
    assert (np.diff(got["p_lost"], axis=1) >= 0).all()
    median = got["median_ignition"]
    assert median.shape == (8, 8)
    for x, y in spreading["fires"]:
        assert median[y, x] == 0
    # Where most members burn a cell by the last tick its median is a tick; where few do, -1.
    assert ((median >= 0) == (p[-1] * 400 >= 200)).all()
    # The default is SPEC's 1000 members over 30 ticks, from the forecaster's seed 0.
    default = farlab.forecast(spreading)
    assert default["members"] == 1000 and default["forecast_seed"] == 0 and default["p_burning"].shape[0] == 30


def test_a_forecast_needs_a_spreading_fire_and_counts_in_range(spreading):
    static = farlab.generate(size=(5, 5), pois=3, fires=2, seed=1)
    with pytest.raises(ValueError, match=r"^env_or_scenario: the field's fire does not spread"):
        farlab.forecast(static)
    with pytest.raises(ValueError, match=r"^env_or_scenario: the field's fire does not spread"):
        farlab.forecast(farlab.Env(static))
    with pytest.raises(ValueError, match=r"^members: 0 is outside 1..10000$"):
        farlab.forecast(spreading, members=0)
    with pytest.raises(ValueError, match=r"^ticks: 1001 is outside 1..1000$"):
        farlab.forecast(spreading, ticks=1001)
    with pytest.raises(TypeError, match=r"^env_or_scenario: expected a farlab.Env"):
        farlab.forecast(5)
