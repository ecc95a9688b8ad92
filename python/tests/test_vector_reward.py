"""reward="vector" (SPEC section 12): each step's four reward parts, whose sum is the scalar reward,
in a reward_space as MO-Gymnasium's environments give it."""

import numpy as np
import pytest

import farlab
from conftest import dynamic_variants, scenario_variants

VARIANTS = dict(scenario_variants(), **{"dynamic " + k: v for k, v in dynamic_variants().items()})


@pytest.mark.parametrize("name", sorted(VARIANTS))
def test_the_vector_holds_the_scalar_reward_in_its_part(name):
    scenario = VARIANTS[name]
    rng = np.random.default_rng(5)
    scalar, vector = farlab.Env(scenario), farlab.Env(scenario, reward="vector")
    assert vector.reward_space.shape == (4,) and vector.reward_space.dtype == np.float64
    parts_seen = set()
    for action in rng.integers(0, 5, 300).tolist():
        _, reward, terminated, truncated, info = scalar.step(action)
        _, parts, terminated_v, truncated_v, info_v = vector.step(action)
        assert parts.shape == (4,)
        assert parts.sum() == reward  # exact: three of the four are 0
        place = farlab.REWARD_PARTS.index(info["reward_part"])
        assert parts[place] == reward and np.count_nonzero(np.delete(parts, place)) == 0
        assert parts in vector.reward_space
        assert (terminated_v, truncated_v, info_v) == (terminated, truncated, info)
        parts_seen.add(info["reward_part"])
        if terminated or truncated:
            scalar.reset()
            vector.reset()
    assert "pow" in parts_seen and len(parts_seen) >= 2


def test_reward_space_bounds_are_the_fields_on_a_hand_worked_field():
    # 5x5: r_col = -G / 25, r_pow = -0.15 / 25; three PoIs land for at most 2 x 3.
    scenario = farlab.generate(size=(5, 5), pois=3, fires=2, obstacles=1, seed=1)
    space = farlab.Env(scenario, reward="vector").reward_space
    assert space.low.tolist()[2:] == [-4.0 / 25, -0.15 / 25]
    assert space.high[0] == 6.0 and space.low[0] == 0.0
    assert space.high.tolist()[2:] == [0.0, 0.0]


def test_vector_env_rewards_are_the_rows_of_each_steps_parts(small):
    n = 6
    scalar = farlab.VectorEnv(small, n, seed=2)
    vector = farlab.VectorEnv(small, n, seed=2, reward="vector")
    assert vector.single_reward_space.shape == (4,)
    rng = np.random.default_rng(9)
    for _ in range(120):
        actions = rng.integers(0, 5, n)
        _, rewards, *_ = scalar.step(actions)
        _, parts, _, _, info = vector.step(actions)
        assert parts.shape == (n, 4)
        np.testing.assert_array_equal(parts.sum(axis=1), rewards)
        np.testing.assert_array_equal(parts[np.arange(n), info["reward_part"]], rewards)


@pytest.mark.parametrize("kind", ["Env", "VectorEnv"])
def test_an_unknown_reward_kind_is_refused(small, kind):
    args = (small,) if kind == "Env" else (small, 2)
    with pytest.raises(ValueError, match="reward: expected 'scalar' or 'vector', got 'vectors'"):
        getattr(farlab, kind)(*args, reward="vectors")
