"""Fleets (SPEC section 10) in Python: Env and VectorEnv with an action per UAV, against sim's own fleet
stepping (farlab.replay_fleet), and a fleet of one as the lone UAV."""

import numpy as np
import pytest

import farlab
from conftest import with_dynamics

K = 2


def fields():
    small = farlab.generate(size=(5, 5), pois=4, fires=2, obstacles=1, seed=1)
    capped = farlab.generate(size=(7, 4), pois=5, fires=3, obstacles=2, seed=2)
    capped["params"]["max_steps"] = 25
    spreading = with_dynamics(farlab.generate(size=(7, 6), pois=6, fires=2, obstacles=2, seed=2), every=2,
                              p_burn=0.2, wind_to="NE", wind_speed=4.0, flee=True)
    return {"small": small, "capped": capped, "spreading": spreading}


FIELDS = fields()


def fly_fleet(env, rng, steps=300):
    """Random joint actions until the fleet is done: the actions, and per joint step the cells, the UAVs'
    rewards, their done flags and the fleet's reward."""
    actions, cells, rewards, done, fleet_rewards = [], [env.cell], [], [], []
    for _ in range(steps):
        joint = rng.integers(0, 5, K)
        _, reward, terminated, truncated, info = env.step(joint)
        actions.append([int(a) for a in joint])
        cells.append(env.cell)
        rewards.append(info["uav_rewards"])
        done.append(info["uav_done"])
        fleet_rewards.append(reward)
        if terminated or truncated:
            assert env.done
            break
    return actions, cells, rewards, done, fleet_rewards


@pytest.mark.parametrize("name", sorted(FIELDS))
def test_env_steps_as_sims_fleet_state(name):
    scenario = FIELDS[name]
    env = farlab.Env(scenario, fleet=K)
    obs, _ = env.reset()
    assert obs.shape == (K, len(farlab.PLANES), env.height, env.width)
    assert env.fleet_size == K
    rng = np.random.default_rng(3)
    for episode in range(4):
        actions, cells, rewards, done, fleet_rewards = fly_fleet(env, rng)
        replay = farlab.replay_fleet(scenario, actions, fleet=K)
        assert cells == replay["cells"]
        assert len(rewards) == len(replay["rewards"])
        for t, (mine, theirs) in enumerate(zip(rewards, replay["rewards"])):
            assert mine.shape == (K,)
            # A UAV done before the step did not fly it: None in the replay, 0 and done here.
            assert [None if r is None else float(m) for m, r in zip(mine, theirs)] == theirs
            assert fleet_rewards[t] == sum(r for r in theirs if r is not None)
        assert done[-1].all()
        assert env.metrics() == replay["metrics"]
        assert env.actions == [[a if not before else None for a, before in zip(joint, was_done)]
                               for joint, was_done in zip(actions, [[False] * K] + [list(d) for d in done[:-1]])]
        env.reset()


def test_a_uav_moving_into_another_collides_and_stays():
    scenario = farlab.generate(size=(5, 5), pois=2, fires=0, obstacles=0, seed=4)
    env = farlab.Env(scenario, fleet=K)
    env.reset()
    x, y = env.cell[0]
    # The first move that stays in the field: UAV 0 makes it, then UAV 1 runs into UAV 0 (SPEC section 10).
    steps = {farlab.N: (0, -1), farlab.E: (1, 0), farlab.S: (0, 1), farlab.W: (-1, 0)}
    action, (dx, dy) = next((a, d) for a, d in steps.items() if 0 <= x + d[0] < 5 and 0 <= y + d[1] < 5)
    _, reward, terminated, truncated, info = env.step(np.array([action, action]))
    assert env.cell == [(x + dx, y + dy), (x, y)]
    assert info["event"][0] in ("blind", "visit")
    assert info["event"][1] == "collision"
    assert info["uav_rewards"][1] < 0
    assert reward == info["uav_rewards"].sum()
    assert list(info["uav_done"]) == [False, False]
    assert env.metrics()["collisions"] == 1
    assert env.metrics()["uavs"][1]["collisions"] == 1


@pytest.mark.parametrize("copy", [True, False])
@pytest.mark.parametrize("name", sorted(FIELDS))
def test_vector_env_equals_n_fleet_envs(name, copy):
    scenario = FIELDS[name]
    n = 5
    vector = farlab.VectorEnv(scenario, n, copy=copy, fleet=K)
    envs = [farlab.Env(scenario, fleet=K) for _ in range(n)]
    obs, _ = vector.reset()
    assert obs.shape == (n, K, len(farlab.PLANES), vector.height, vector.width)
    assert np.array_equal(obs, np.stack([env.reset()[0] for env in envs]))
    rng = np.random.default_rng(8)
    ended = 0
    for _ in range(300):
        actions = rng.integers(0, 5, (n, K))
        obs, reward, terminated, truncated, info = vector.step(actions)
        assert info["uav_rewards"].shape == (n, K) and info["uav_done"].shape == (n, K)
        for i, env in enumerate(envs):
            env_obs, env_reward, env_terminated, env_truncated, env_info = env.step(actions[i])
            assert reward[i] == env_reward
            assert (terminated[i], truncated[i]) == (env_terminated, env_truncated)
            assert np.array_equal(info["uav_rewards"][i], env_info["uav_rewards"])
            assert np.array_equal(info["uav_done"][i], env_info["uav_done"])
            assert [farlab.EVENTS[e] if e >= 0 else None for e in info["event"][i]] == env_info["event"]
            if env_terminated or env_truncated:
                ended += 1
                assert np.array_equal(info["final_obs"][i], env_obs)
                assert vector.metrics()[i] == env.metrics()
                env_obs, _ = env.reset()
            assert np.array_equal(obs[i], env_obs)
    assert ended > 0


def test_spaces_are_per_uav():
    scenario = FIELDS["small"]
    env = farlab.Env(scenario, fleet=3)
    assert env.action_space.shape == (3,) and list(env.action_space.nvec) == [5, 5, 5]
    assert env.observation_space.shape == (3, len(farlab.PLANES), env.height, env.width)
    assert env.action_space.sample() in env.action_space
    vector = farlab.VectorEnv(scenario, 4, fleet=3)
    assert vector.single_action_space.shape == (3,)
    assert vector.action_space.shape == (4, 3)
    assert vector.observation_space.shape == (4, 3, len(farlab.PLANES), vector.height, vector.width)
    vector.reset()
    vector.step(vector.action_space.sample())


def test_a_fleet_of_one_is_the_lone_uav():
    scenario = FIELDS["spreading"]
    lone, one = farlab.Env(scenario), farlab.Env(scenario, fleet=1)
    assert one.fleet_size == 1
    assert one.action_space.n == 5
    rng = np.random.default_rng(2)
    for _ in range(100):
        a = int(rng.integers(0, 5))
        first, second = lone.step(a), one.step(a)
        assert np.array_equal(first[0], second[0]) and first[1:] == second[1:]
        if first[2] or first[3]:
            break
    assert lone.metrics() == one.metrics()


def test_bad_joint_actions_raise_a_clear_error():
    scenario = FIELDS["small"]
    env = farlab.Env(scenario, fleet=K)
    env.reset()
    with pytest.raises(ValueError, match=r"action: expected 2 actions, one per UAV of the fleet .*shape \(2,\)\), got 1"):
        env.step([0])
    with pytest.raises(ValueError, match=r"action\[1\]"):
        env.step([0, 7])
    with pytest.raises(TypeError, match="action"):
        env.step(1.5)
    vector = farlab.VectorEnv(scenario, 3, fleet=K)
    vector.reset()
    for bad in (np.zeros(3, int), np.zeros((3, 3), int), np.zeros((2, 2), int)):
        with pytest.raises(ValueError, match=r"actions: expected an int array of shape \(3, 2\)"):
            vector.step(bad)
    with pytest.raises(TypeError, match=r"actions: expected an int array of shape \(3, 2\)"):
        vector.step([[0, 0], [0]])
    with pytest.raises(ValueError, match="fleet"):
        farlab.Env(scenario, fleet=9)
    with pytest.raises(TypeError, match="fleet"):
        farlab.Env(scenario, fleet="2")


def test_a_fleets_trajectory_is_a_v3_file_and_its_picture_an_image():
    scenario = FIELDS["small"]
    env = farlab.Env(scenario, fleet=K, render_mode="rgb_array")
    env.reset(seed=1)
    env.step(np.zeros(K, int))
    trajectory = env.trajectory()
    assert trajectory["format"] == "farlab-trajectory/3"
    assert len(trajectory["actions"]) == 1 and len(trajectory["actions"][0]) == K
    assert len(trajectory["cells"]) == 2 and len(trajectory["cells"][0]) == K
    image = env.render()
    assert image.ndim == 3 and image.shape[2] == 3 and image.std() > 0


def test_what_a_fleet_cannot_do_says_so():
    scenario = FIELDS["small"]
    with pytest.raises(ValueError, match="reward=\"vector\""):
        farlab.Env(scenario, fleet=K, reward="vector")
