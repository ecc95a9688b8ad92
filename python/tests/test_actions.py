"""Actions as ints 0..4 or as the letters of trajectory files (SPEC section 5), wherever an action goes:
Python reads its own trajectory files back into replay, Env and VectorEnv."""

import numpy as np
import pytest

import farlab
from conftest import fly

LETTERS = "NESWL"


def test_python_round_trips_its_own_trajectory_files(forest8, tmp_path):
    env = farlab.Env(forest8)
    fly(env, np.random.default_rng(4).integers(0, 5, 300).tolist())
    path = tmp_path / "t.json"
    farlab.write_trajectory(path, env.trajectory())
    trajectory = farlab.read_trajectory(path)
    assert set(trajectory["actions"]) <= set(LETTERS)

    replayed = farlab.replay(trajectory["scenario"], trajectory["actions"])
    assert [list(c) for c in replayed["cells"]] == trajectory["cells"]
    assert replayed["metrics"] == trajectory["metrics"]

    again = farlab.Env(trajectory["scenario"])
    fly(again, trajectory["actions"])
    assert again.trajectory() == trajectory

    vector = farlab.VectorEnv(trajectory["scenario"], 2)
    for letter in trajectory["actions"]:
        vector.step([letter, letter])
    assert vector.metrics() == [trajectory["metrics"]] * 2


def test_letters_and_ints_are_the_same_actions(small):
    ints = [1, 2, 3, 0, 1, 1, 4]
    letters = "".join(LETTERS[a] for a in ints)
    expected = farlab.replay(small, ints)
    for given in (letters, list(letters), tuple(letters), np.array(list(letters)),
                  ["E", 2, np.int64(3), "N", np.uint8(1), "E", 4], np.array(ints, np.int8)):
        assert farlab.replay(small, given) == expected
    assert farlab.ACTIONS == tuple(LETTERS)

    by_letter, by_int = farlab.Env(small), farlab.Env(small)
    for letter, a in zip(letters, ints):
        step_letter, step_int = by_letter.step(np.str_(letter)), by_int.step(a)
        assert np.array_equal(step_letter[0], step_int[0]) and step_letter[1:] == step_int[1:]
    assert by_letter.actions == by_int.actions == ints


@pytest.mark.parametrize("copy", [True, False])
def test_vector_env_takes_letters_as_a_str_a_list_or_an_array(small, copy):
    n = 5
    by_letter, by_int = farlab.VectorEnv(small, n, copy=copy), farlab.VectorEnv(small, n, copy=copy)
    rng = np.random.default_rng(9)
    for k in range(60):
        ints = rng.integers(0, 5, n)
        letters = "".join(LETTERS[a] for a in ints)
        given = (letters, list(letters), np.array(list(letters)))[k % 3]
        with_letters, with_ints = by_letter.step(given), by_int.step(ints)
        for a, b in zip(with_letters[:4], with_ints[:4]):
            assert np.array_equal(a, b)
    assert by_letter.metrics() == by_int.metrics()
