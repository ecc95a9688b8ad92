"""Bad arguments and bad files raise Python exceptions with farlab-headless's one-line messages, and
nothing crashes the interpreter."""

import json
import subprocess
import sys
import textwrap

import pytest

import farlab

GOOD = {"format": "farlab-scenario/1", "name": "g", "width": 4, "height": 3, "base": [0, 0], "fires": [[3, 2]],
        "obstacles": [], "pois": [[1, 1]]}


def bad(**change):
    return {**GOOD, **change}


BAD_FILES = {
    "empty": "",
    "not_json": "{ width: 4 }",
    "wrong_format": json.dumps(bad(format="farlab-scenario/9")),
    "size_as_string": json.dumps(bad(width="4")),
    "too_large": json.dumps(bad(width=65)),
    "cell_outside": json.dumps(bad(fires=[[4, 0]])),
    "poi_on_fire": json.dumps(bad(pois=[[3, 2]])),
    "fire_on_base": json.dumps(bad(fires=[[0, 0]])),
    "bad_param": json.dumps(bad(params={"CE": 0})),
    "d_mod_below_d_high": json.dumps(bad(params={"d_high": 2.0, "d_mod": 1.0})),
}


@pytest.mark.parametrize("name", sorted(BAD_FILES))
def test_bad_scenario_files_raise_the_command_line_message(name, tmp_path, headless):
    path = tmp_path / f"{name}.json"
    path.write_text(BAD_FILES[name])
    with pytest.raises(ValueError) as error:
        farlab.Env(path)
    assert isinstance(error.value, farlab.FileError)
    assert "\n" not in str(error.value) and str(error.value).startswith(str(path))
    result = headless("render", "--scenario", path, "-o", tmp_path / "out.png")
    assert result.returncode == 2
    assert result.stderr.strip() == f"farlab-headless: {error.value}"
    assert not (tmp_path / "out.png").exists()


def test_a_missing_file_is_named(tmp_path, headless):
    path = tmp_path / "nowhere.json"
    with pytest.raises(farlab.FileError) as error:
        farlab.read_scenario(path)
    assert headless("render", "--scenario", path, "-o", tmp_path / "o.png").stderr.strip() == \
        f"farlab-headless: {error.value}"


def test_bad_scenario_dicts_name_the_field():
    with pytest.raises(farlab.FileError, match=r"^scenario: fires\[0\]: "):
        farlab.Env(bad(fires=[[9, 9]]))
    with pytest.raises(farlab.FileError, match=r"^scenario: width: must be an integer"):
        farlab.Env(bad(width=4.5))
    with pytest.raises(TypeError, match="scenario: expected a path or a dict in the scenario format, got int"):
        farlab.Env(12)


def test_bad_actions_and_states():
    env = farlab.Env(GOOD)
    for action, shown in ((5, "5"), (-1, "-1"), (2**40, str(2**40)), ("X", "'X'"), ("n", "'n'"), ("NE", "'NE'")):
        with pytest.raises(ValueError, match=rf"^action: {shown} is not an action \(0..4 or N, E, S, W, L\)$"):
            env.step(action)
    for action, kind in ((1.5, "float"), (True, "bool"), (None, "NoneType")):
        with pytest.raises(TypeError, match=rf"^action: expected an action \(0..4 or N, E, S, W, L\), got {kind}$"):
            env.step(action)
    with pytest.raises(ValueError, match=r"^seed: -1 is outside 0..2\*\*64-1$"):
        farlab.Env(GOOD, seed=-1)
    with pytest.raises(TypeError, match=r"^seed: expected an int, got float$"):
        env.reset(seed=1.5)
    with pytest.raises(ValueError, match=r"^actions\[1\]: 7 is not an action"):
        farlab.replay(GOOD, [0, 7])
    with pytest.raises(ValueError, match=r"^actions\[2\]: 'x' is not an action"):
        farlab.replay(GOOD, "ESx")
    with pytest.raises(ValueError, match=r"^render_size\[0\]: 10 is outside 64..8192$"):
        farlab.Env(GOOD, render_size=(10, 100))
    with pytest.raises(ValueError, match="^render_mode: 'human' is not a render mode"):
        farlab.Env(GOOD, render_mode="human")
    with pytest.raises(ValueError, match="^n: 0 is outside 1..1048576$"):
        farlab.VectorEnv(GOOD, 0)


def test_writing_into_a_missing_folder_is_an_os_error(tmp_path):
    with pytest.raises(OSError, match="cannot write"):
        farlab.write_scenario(tmp_path / "no" / "such" / "field.json", GOOD)
    assert not (tmp_path / "no").exists()


def test_bad_planner_arguments_raise_the_command_line_message(tmp_path, headless):
    path = tmp_path / "field.json"
    farlab.write_scenario(path, GOOD)
    for args, flags in (
        (dict(name="sarsa"), ["--planner", "sarsa"]),
        (dict(name="qlearning", preset="fast"), ["--planner", "qlearning", "--preset", "fast"]),
    ):
        with pytest.raises(ValueError) as error:
            farlab.Planner(scenario=path, **args)
        result = headless("train", "--scenario", path, "--out", tmp_path / "run", *flags)
        assert result.returncode == 2
        assert result.stderr.strip() == f"farlab-headless: {error.value}"
    for name, value, setting in (("discount", 2.0, "discount=2.0"), ("nosuch", 1, "nosuch=1"),
                                 ("episodes", "many", "episodes=many")):
        with pytest.raises(ValueError) as error:
            farlab.Planner("qlearning", path, values={name: value})
        result = headless("train", "--scenario", path, "--out", tmp_path / "run", "--set", setting)
        assert result.returncode == 2
        assert result.stderr.strip() == f"farlab-headless: --set {error.value}"
    with pytest.raises(ValueError, match="act: the environment's scenario is not the one this planner was made for"):
        farlab.Planner("qlearning", path).act(farlab.Env(bad(pois=[[2, 1]])))


def test_nothing_crashes_the_interpreter():
    """Garbage of every kind into every entry point, in a child interpreter: each call must raise a
    Python exception, and the child must end normally."""
    script = textwrap.dedent("""
        import farlab, numpy as np
        good = %r
        env, vector = farlab.Env(good), farlab.VectorEnv(good, 2)
        calls = [
            lambda: farlab.Env(None), lambda: farlab.Env({}), lambda: farlab.Env({"format": []}),
            lambda: farlab.Env(dict(good, pois=[[1, 1]] * 300)), lambda: farlab.Env(dict(good, width=1e300)),
            lambda: farlab.Env(dict(good, params={"CE": float("nan")})), lambda: farlab.Env(b"x"),
            lambda: farlab.Env(good, seed=-1), lambda: farlab.VectorEnv(good, -5), lambda: farlab.VectorEnv(good, 2**40),
            lambda: env.step(None), lambda: env.step(1.5), lambda: env.step(2**70),
            lambda: vector.step(None), lambda: vector.step("ab"), lambda: vector.step(np.array([[1, 2]])),
            lambda: vector.step(np.array([2**40, 0])), lambda: vector.step(np.array([1, 2], np.uint64) + 2**63),
            lambda: vector.step(np.array([1.0, 2.0])), lambda: vector.step(np.array([True, False])),
            lambda: farlab.replay(good, None), lambda: farlab.replay(good, [1, "x"]),
            lambda: env.step("\\ud800"), lambda: farlab.replay(good, "N\\ud800"), lambda: vector.step(["N", b"E"]),
            lambda: vector.step(np.array(["N", "\\ud800"])), lambda: farlab.replay(good, iter([1])),
            lambda: farlab.read_trajectory("/"), lambda: farlab.read_scenario("/dev/null"),
            lambda: farlab.write_trajectory("/tmp/x.json", {"format": "farlab-trajectory/1"}),
            lambda: farlab.check_trajectory(42), lambda: farlab.generate(size=(0, 0), pois=1),
            lambda: farlab.generate(size=(64, 64), pois=10**6), lambda: farlab.generate(preset=3),
            lambda: farlab.Planner("oracle", good).act(None), lambda: farlab.Planner("ga", good).train(episodes=-1),
            lambda: farlab.Planner("qlearning", good, values={"discount": float("inf")}),
            lambda: farlab.Planner("qlearning", good, values=[1]),
        ]
        for i, call in enumerate(calls):
            try:
                call()
            except Exception as e:
                assert "\\n" not in str(e), (i, str(e))  # one line each
            else:
                raise SystemExit(f"call {i} raised nothing")
        print("survived", len(calls))
    """) % (GOOD,)
    result = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=120)
    assert result.returncode == 0, result.stderr
    assert result.stdout.startswith("survived")
