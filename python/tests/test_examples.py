"""The examples reach full coverage on the small field: tabular Q-learning always, DQN where PyTorch is."""

import pytest

import farlab


def test_tabular_q_learning_on_env_covers_the_small_field(small):
    import q_learning
    env = farlab.Env(small)
    q = q_learning.train(env, episodes=3000, seed=0)
    metrics = q_learning.greedy_episode(env, q)
    assert metrics["coverage"] == 1.0 and metrics["returned"] is True and metrics["collisions"] == 0


def test_dqn_on_vector_env_covers_the_small_field(small):
    torch = pytest.importorskip("torch", reason="PyTorch is not installed (the DQN example needs it, farlab not)")
    import dqn
    torch.set_num_threads(1)
    metrics = dqn.greedy_episode(small, dqn.train(small, steps=3000, seed=0))
    assert metrics["coverage"] == 1.0 and metrics["returned"] is True
