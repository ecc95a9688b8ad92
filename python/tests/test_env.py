"""farlab.Env against the sim's C++ replay, farlab-headless evaluate and the plain-Python environment."""

import json

import numpy as np
import pytest

import farlab
from conftest import fly, scenario_variants
from plain_env import PlainEnv

VARIANTS = scenario_variants()


@pytest.mark.parametrize("name", sorted(VARIANTS))
def test_episode_equals_the_cpp_replay_exactly(name):
    scenario = VARIANTS[name]
    rng = np.random.default_rng(11)
    for _ in range(20):
        env = farlab.Env(scenario)
        actions = rng.integers(0, 5, 400).tolist()
        _, cells, rewards, events, parts = fly(env, actions)
        replayed = farlab.replay(scenario, actions)
        assert cells == replayed["cells"]
        assert rewards == replayed["rewards"]  # exact, not approximate
        assert events == replayed["events"]
        assert parts == replayed["reward_parts"]
        assert env.metrics() == replayed["metrics"]


def test_trajectory_written_from_python_passes_farlab_headless_evaluate(forest8, tmp_path, headless):
    env = farlab.Env(forest8)
    rng = np.random.default_rng(5)
    fly(env, rng.integers(0, 5, 300).tolist())
    path = tmp_path / "trajectory.json"
    farlab.write_trajectory(path, env.trajectory())
    result = headless("evaluate", "--trajectory", path)
    assert result.returncode == 0, result.stderr
    assert farlab.check_trajectory(path) == []

    # The same check catches a trajectory whose metrics do not follow from its actions.
    tampered = json.loads(path.read_text())
    tampered["metrics"]["reward"] += 0.5
    path.write_text(json.dumps(tampered))
    assert headless("evaluate", "--trajectory", path).returncode == 1
    assert farlab.check_trajectory(path) == [
        f"metrics.reward: file has {tampered['metrics']['reward']}, replay gives {env.metrics()['reward']}"]


@pytest.mark.parametrize("name", sorted(VARIANTS))
def test_env_equals_the_plain_python_environment(name):
    scenario = VARIANTS[name]
    env, plain = farlab.Env(scenario), PlainEnv(scenario)
    rng = np.random.default_rng(2)
    obs, _ = env.reset()
    expected, _ = plain.reset()
    ends = 0
    for a in rng.integers(0, 5, 3000).tolist():
        assert np.array_equal(obs, expected)
        obs, reward, terminated, truncated, info = env.step(a)
        expected, plain_reward, plain_terminated, plain_truncated, plain_info = plain.step(a)
        assert (reward, terminated, truncated, info) == (plain_reward, plain_terminated, plain_truncated, plain_info)
        if terminated or truncated:
            ends += 1
            obs, _ = env.reset()
            expected, _ = plain.reset()
    assert ends >= 5


def test_observation_planes_at_the_start(small):
    env = farlab.Env(small)
    obs, info = env.reset()
    assert info == {}
    assert obs.dtype == np.float32 and obs.shape == (8, 5, 5)
    assert farlab.PLANES == ("fire", "obstacle", "unvisited_high", "unvisited_moderate", "unvisited_low", "uav",
                             "base", "battery")
    plane = dict(zip(farlab.PLANES, obs))
    for name, cells in (("fire", small["fires"]), ("obstacle", small["obstacles"])):
        assert sorted((int(x), int(y)) for y, x in zip(*np.nonzero(plane[name]))) == sorted(map(tuple, cells))
    pois = plane["unvisited_high"] + plane["unvisited_moderate"] + plane["unvisited_low"]
    assert sorted((int(x), int(y)) for y, x in zip(*np.nonzero(pois))) == sorted(map(tuple, small["pois"]))
    bx, by = small["base"]
    assert plane["uav"][by, bx] == 1 and plane["uav"].sum() == 1
    assert plane["base"][by, bx] == 1 and plane["base"].sum() == 1
    assert np.all(plane["battery"] == 1.0)
    assert obs in env.observation_space


def test_battery_plane_and_steps_follow_the_energy(small):
    env = farlab.Env(small)
    env.reset()
    obs, *_ = env.step(farlab.W)  # out of the field from the top-left base: E_base only
    assert env.steps == 1 and env.battery == 10.0 - 0.055
    assert np.all(obs[7] == np.float32((10.0 - 0.055) / 10.0))


def test_step_cap_truncates_and_battery_terminates():
    capped = farlab.generate(size=(4, 4), pois=1, seed=1)
    capped["params"]["max_steps"] = 3
    env = farlab.Env(capped)
    flags = [env.step(farlab.W)[2:4] for _ in range(3)]
    assert flags == [(False, False), (False, False), (False, True)]
    assert env.metrics()["returned"] is False

    drained = farlab.generate(size=(4, 4), pois=1, seed=1)
    drained["params"]["CE"] = 0.11  # two steps of 0.055
    env = farlab.Env(drained)
    assert [env.step(farlab.W)[2:4] for _ in range(2)] == [(False, False), (True, False)]


def test_landing_on_the_base_terminates_with_the_end_reward(small):
    env = farlab.Env(small)
    _, reward, terminated, truncated, info = env.step(farlab.L)
    assert (reward, terminated, truncated, info) == (0.0, True, False, {"event": "landed", "reward_part": "end"})
    assert env.metrics()["returned"] is True
    with pytest.raises(RuntimeError, match="the episode has ended: call reset"):
        env.step(farlab.N)
    env.reset()
    assert env.step(farlab.W)[2] is False


def test_seeding_is_deterministic(forest8):
    a, b = farlab.Env(forest8, seed=9), farlab.Env(forest8, seed=9)
    for env in (a, b):
        env.reset(seed=4)
    assert a.seed == b.seed == 4
    runs = []
    for env in (a, b):
        steps = []
        for _ in range(200):
            obs, reward, terminated, truncated, _ = env.step(env.action_space.sample())
            steps.append((obs.tobytes(), reward, terminated, truncated))
            if terminated or truncated:
                env.reset()
        runs.append(steps)
    assert runs[0] == runs[1]
    samples = [[farlab.Env(forest8, seed=s).action_space.sample() for _ in range(30)] for s in (1, 1, 2)]
    assert samples[0] == samples[1] != samples[2]


@pytest.mark.parametrize("scenario", [farlab.generate(size=(5, 5), pois=3, fires=2, obstacles=1, seed=1),
                                      farlab.generate(size=(16, 16), pois=200, seed=3)])
def test_visited_and_cell_give_the_tabular_state(scenario):
    env = farlab.Env(scenario)
    pois = [tuple(p) for p in scenario["pois"]]
    visits = []
    rng = np.random.default_rng(3)
    for a in rng.integers(0, 4, 2000).tolist():
        _, _, terminated, truncated, info = env.step(a)
        if info["event"] == "visit":
            visits.append(pois.index(env.cell))
            assert env.visited >> visits[-1] & 1
        if terminated or truncated:
            break
    assert env.visited == sum(1 << k for k in visits)
    assert max(visits) >= 64 or len(pois) < 64


def test_render_is_the_figure_farlab_headless_render_draws(forest8, tmp_path, headless):
    env = farlab.Env(forest8, render_mode="rgb_array", render_size=(320, 256))
    rng = np.random.default_rng(8)
    fly(env, rng.integers(0, 5, 40).tolist())
    image = env.render()
    assert image.shape == (256, 320, 3) and image.dtype == np.uint8
    path = tmp_path / "t.json"
    farlab.write_trajectory(path, env.trajectory(planner=""))
    result = headless("render", "--trajectory", path, "--width", 320, "--height", 256, "-o", tmp_path / "t.png")
    assert result.returncode == 0, result.stderr
    assert np.array_equal(image, read_png_rgb(tmp_path / "t.png"))


def read_png_rgb(path):
    """The pixels of an 8-bit RGB or RGBA PNG without interlacing (what render/png_file writes)."""
    import struct
    import zlib
    data = path.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    pos, idat, header = 8, b"", None
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    width, height, depth, colour, _, _, interlace = header
    assert depth == 8 and colour in (2, 6) and interlace == 0
    channels = 3 if colour == 2 else 4
    raw = np.frombuffer(zlib.decompress(idat), np.uint8).reshape(height, 1 + width * channels)
    rows = np.zeros((height, width * channels), np.int32)
    for y in range(height):  # undo the per-row filters of the PNG specification
        kind, line = raw[y, 0], raw[y, 1:].astype(np.int32)
        up = rows[y - 1] if y else np.zeros_like(line)
        if kind == 0:
            rows[y] = line
        elif kind == 2:
            rows[y] = (line + up) & 255
        else:
            out = np.zeros_like(line)
            for i in range(line.size):
                left = out[i - channels] if i >= channels else 0
                upper_left = up[i - channels] if i >= channels else 0
                if kind == 1:
                    predictor = left
                elif kind == 3:
                    predictor = (left + up[i]) // 2
                else:
                    p = left + up[i] - upper_left
                    pa, pb, pc = abs(p - left), abs(p - up[i]), abs(p - upper_left)
                    predictor = left if pa <= pb and pa <= pc else up[i] if pb <= pc else upper_left
                out[i] = (line[i] + predictor) & 255
            rows[y] = out
    return rows.reshape(height, width, channels)[:, :, :3].astype(np.uint8)
