"""The examples reach full coverage: tabular Q-learning on the small field, DQN (where PyTorch is) on a tiny one."""

import pytest

import farlab


def test_tabular_q_learning_on_env_covers_the_small_field(small):
    import q_learning
    env = farlab.Env(small)
    q = q_learning.train(env, episodes=3000, seed=0)
    metrics = q_learning.greedy_episode(env, q)
    assert metrics["coverage"] == 1.0 and metrics["returned"] is True and metrics["collisions"] == 0


def test_dqn_on_vector_env_covers_a_tiny_field():
    """The example's own run (5x5, 3000 calls of 32 steps, 128 hidden units) takes minutes on one core; its
    test learns the same way on a 3x3 field with one PoI, with a smaller network synced more often."""
    torch = pytest.importorskip("torch", reason="PyTorch is not installed (the DQN example needs it, farlab not)")
    import dqn
    torch.set_num_threads(1)
    tiny = farlab.generate(size=(3, 3), pois=1, fires=1, seed=1)
    online = dqn.train(tiny, steps=600, hidden=64, batch=64, sync=25, seed=0)
    metrics = dqn.greedy_episode(tiny, online)
    assert metrics["coverage"] == 1.0 and metrics["returned"] is True
