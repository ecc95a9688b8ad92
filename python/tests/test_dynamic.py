"""farlab.Env and farlab.VectorEnv on dynamic fields (SPEC section 7) against the sim's C++ replay:
cells, rewards, events, every metric (lost among them) and the observation at every step."""

import numpy as np
import pytest

import farlab
from conftest import dynamic_variants, fly

VARIANTS = dynamic_variants()
FIRE_SEEDS = (0, 1, 7, 2**63 + 5)


def replayed_observation(replayed, k, shape):
    """State k's observation as sim writes it, laid out as farlab.Env gives it: the planes, then
    the battery fraction as a plane of its own."""
    flat = replayed["observations"][k]
    planes, height, width = shape
    obs = np.empty(shape, np.float32)
    obs[:planes - 1] = flat[:-1].reshape(planes - 1, height, width)
    obs[planes - 1] = flat[-1]
    return obs


def realisation(name, fire_seed):
    scenario = dict(VARIANTS[name])
    scenario["dynamics"] = dict(scenario["dynamics"], seed=fire_seed)
    return scenario


@pytest.mark.parametrize("fire_seed", FIRE_SEEDS)
@pytest.mark.parametrize("name", sorted(VARIANTS))
def test_env_equals_the_cpp_replay_at_every_step(name, fire_seed):
    scenario = realisation(name, fire_seed)
    rng = np.random.default_rng(fire_seed % 1000 + 17)
    lost = 0
    for _ in range(6):
        env = farlab.Env(scenario)
        actions = rng.integers(0, 5, 300).tolist()
        observations, cells, rewards, events, parts = fly(env, actions)
        replayed = farlab.replay(scenario, actions, observations=True)
        assert cells == replayed["cells"]
        assert rewards == replayed["rewards"]  # exact
        assert events == replayed["events"]
        assert parts == replayed["reward_parts"]
        assert env.metrics() == replayed["metrics"]
        assert "lost" in env.metrics() and "visited" in env.metrics()
        assert len(observations) == len(replayed["observations"])
        for k, seen in enumerate(observations):
            assert np.array_equal(seen, replayed_observation(replayed, k, seen.shape)), f"step {k}"
        lost += env.metrics()["lost"]
    assert lost > 0  # the fire reached PoIs: the lost count and the planes it empties were checked


@pytest.mark.parametrize("name", sorted(VARIANTS))
def test_a_reset_with_a_fire_seed_flies_that_realisation(name):
    env = farlab.Env(VARIANTS[name])
    assert env.fire_seed == VARIANTS[name]["dynamics"]["seed"]
    rng = np.random.default_rng(5)
    for fire_seed in (3, 2**64 - 1, None):
        env.reset(options=None if fire_seed is None else {"fire_seed": fire_seed})
        flown = realisation(name, fire_seed) if fire_seed is not None else VARIANTS[name]
        assert env.fire_seed == flown["dynamics"]["seed"]
        actions = rng.integers(0, 5, 300).tolist()
        observations, cells, rewards, events, _ = fly(env, actions)
        replayed = farlab.replay(flown, actions, observations=True)
        assert (cells, rewards, events) == (replayed["cells"], replayed["rewards"], replayed["events"])
        assert env.metrics() == replayed["metrics"]
        for k, seen in enumerate(observations):
            assert np.array_equal(seen, replayed_observation(replayed, k, seen.shape)), f"step {k}"
        assert env.trajectory()["scenario"]["dynamics"]["seed"] == flown["dynamics"]["seed"]


def test_a_fire_seed_needs_a_spreading_fire_and_is_the_one_option():
    env = farlab.Env(farlab.generate(preset="forest8", seed=1))
    assert env.fire_seed is None
    with pytest.raises(ValueError, match=r"options\['fire_seed'\]: the field's fire does not spread"):
        env.reset(options={"fire_seed": 1})
    spreading = farlab.Env(VARIANTS[sorted(VARIANTS)[0]])
    with pytest.raises(ValueError, match="options: unknown key 'fire'"):
        spreading.reset(options={"fire": 1})
    with pytest.raises(ValueError, match=r"options\['fire_seed'\]: -1 is outside"):
        spreading.reset(options={"fire_seed": -1})
    with pytest.raises(TypeError, match=r"options\['fire_seed'\]: expected an int"):
        spreading.reset(options={"fire_seed": "7"})


@pytest.mark.parametrize("copy", [True, False])
@pytest.mark.parametrize("name", sorted(VARIANTS))
def test_vector_env_equals_the_cpp_replay_of_each_slot(name, copy):
    scenario = VARIANTS[name]
    n = 5
    vector = farlab.VectorEnv(scenario, n, copy=copy)
    obs, _ = vector.reset()
    shape = obs.shape[1:]
    actions = [[] for _ in range(n)]
    seen = [[obs[i].copy()] for i in range(n)]
    rewards = [[] for _ in range(n)]
    rng = np.random.default_rng(4)
    ended = 0
    for _ in range(250):
        step = rng.integers(0, 5, n)
        obs, reward, terminated, truncated, info = vector.step(step)
        for i in range(n):
            actions[i].append(int(step[i]))
            rewards[i].append(reward[i])
            if not (terminated[i] or truncated[i]):
                seen[i].append(obs[i].copy())
                continue
            seen[i].append(info["final_obs"][i])
            replayed = farlab.replay(scenario, actions[i], observations=True)
            assert rewards[i] == replayed["rewards"]
            assert vector.metrics()[i] == replayed["metrics"]
            for k, o in enumerate(seen[i]):
                assert np.array_equal(o, replayed_observation(replayed, k, shape)), f"slot {i}, step {k}"
            ended += 1
            actions[i], seen[i], rewards[i] = [], [obs[i].copy()], []
    assert ended >= n


def test_trajectory_of_a_dynamic_episode_is_v2_with_lost_and_checks_out(tmp_path):
    scenario = VARIANTS["flee"]
    env = farlab.Env(scenario)
    rng = np.random.default_rng(3)
    for a in rng.integers(0, 5, 200).tolist():
        if env.step(a)[2] or env.done:
            break
    trajectory = env.trajectory()
    assert trajectory["format"] == "farlab-trajectory/2"
    assert trajectory["metrics"]["lost"] == env.metrics()["lost"]
    path = tmp_path / "t.json"
    farlab.write_trajectory(path, trajectory)
    assert farlab.check_trajectory(path) == []


def test_static_metrics_keep_the_names_of_section_3(small):
    env = farlab.Env(small)
    env.step(farlab.E)
    assert "lost" not in env.metrics() and "lost" not in farlab.replay(small, [farlab.E])["metrics"]
