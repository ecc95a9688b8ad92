"""farlab.VectorEnv against n independent farlab.Env."""

import numpy as np
import pytest

import farlab
from conftest import scenario_variants

VARIANTS = scenario_variants()


@pytest.mark.parametrize("copy", [True, False])
@pytest.mark.parametrize("name", sorted(VARIANTS))
def test_vector_env_equals_n_independent_envs(name, copy):
    scenario = VARIANTS[name]
    n = 7
    vector = farlab.VectorEnv(scenario, n, copy=copy)
    envs = [farlab.Env(scenario) for _ in range(n)]
    obs, info = vector.reset()
    assert info == {}
    assert np.array_equal(obs, np.stack([env.reset()[0] for env in envs]))
    rng = np.random.default_rng(6)
    ended = 0
    for _ in range(400):
        actions = rng.integers(0, 5, n)
        obs, reward, terminated, truncated, info = vector.step(actions)
        for i, env in enumerate(envs):
            env_obs, env_reward, env_terminated, env_truncated, env_info = env.step(int(actions[i]))
            assert reward[i] == env_reward
            assert (terminated[i], truncated[i]) == (env_terminated, env_truncated)
            assert farlab.EVENTS[info["event"][i]] == env_info["event"]
            assert farlab.REWARD_PARTS[info["reward_part"][i]] == env_info["reward_part"]
            if env_terminated or env_truncated:
                ended += 1
                assert info["_final_obs"][i]
                assert info["final_obs"].dtype == object
                assert np.array_equal(info["final_obs"][i], env_obs)
                assert vector.metrics()[i] == env.metrics()
                env_obs, _ = env.reset()
            else:
                assert "_final_obs" not in info or (not info["_final_obs"][i] and info["final_obs"][i] is None)
            assert np.array_equal(obs[i], env_obs)
    assert ended >= n


def test_outputs_are_fresh_with_copy_and_kept_read_only_without(small):
    fresh = farlab.VectorEnv(small, 3, copy=True)
    first = fresh.step(np.zeros(3, np.int64))
    second = fresh.step(np.zeros(3, np.int64))
    assert first[0] is not second[0] and first[0].flags.writeable
    kept = farlab.VectorEnv(small, 3, copy=False)
    first = kept.step(np.zeros(3, np.int64))
    second = kept.step(np.zeros(3, np.int64))
    assert first[0] is second[0] and not first[0].flags.writeable
    with pytest.raises(ValueError):
        first[0][0, 0, 0, 0] = 5


def test_spaces_follow_gymnasium_vector_conventions(small):
    vector = farlab.VectorEnv(small, 4, seed=2)
    assert vector.num_envs == 4
    assert vector.single_observation_space.shape == (8, 5, 5)
    assert vector.observation_space.shape == (4, 8, 5, 5)
    assert vector.single_action_space.n == 5
    actions = vector.action_space.sample()
    assert actions.shape == (4,) and actions in vector.action_space
    obs, *_ = vector.step(actions)
    assert obs in vector.observation_space


def test_bad_actions_raise_and_move_no_episode(small):
    vector = farlab.VectorEnv(small, 3, copy=True)
    reference = farlab.VectorEnv(small, 3, copy=True)
    for bad, message in (
        (np.array([0, 1, 5]), r"^actions\[2\]: 5 is not an action \(0..4 or N, E, S, W, L\)$"),
        (np.array([-1, 1, 2]), r"^actions\[0\]: -1 is not an action"),
        (np.array([1, 2], np.uint64) + 2**63, r"^actions\[0\]: 9223372036854775809 is not an action"),
        (np.zeros(4, np.int64), r"^actions: expected 3 actions, one per environment, got 4$"),
        ("NESW", r"^actions: expected 3 actions, one per environment, got 4$"),
        (np.zeros((3, 1), np.int64), r"^actions: expected a one-dimensional sequence of actions, got shape \(3, 1\)$"),
        (np.zeros(3), r"^actions: expected integers or action letters, got dtype float64$"),
        ("NEX", r"^actions\[2\]: 'X' is not an action"),
    ):
        with pytest.raises(ValueError, match=message):
            vector.step(bad)
    actions = np.array([1, 2, 3])
    assert all(np.array_equal(a, b) for a, b in zip(vector.step(actions)[:4], reference.step(actions)[:4]))
    assert np.array_equal(vector.step([0, 1, 2])[0], reference.step(np.array([0, 1, 2], np.uint8))[0])
