"""A walk over farlab's public API: every public function, class and method, called with each of its
arguments of a wrong type or out of range (the others good), with an unknown keyword and without its
required arguments, raises a TypeError or ValueError of one line that names the argument (pybind11's own
conversions would answer with a dump of every signature the call may take, over several lines)."""

import inspect

import numpy as np
import pytest

import farlab

GOOD = {"format": "farlab-scenario/1", "name": "g", "width": 4, "height": 3, "base": [0, 0], "fires": [[3, 2]],
        "obstacles": [], "pois": [[1, 1]]}
SPREADING = dict(GOOD, format="farlab-scenario/2", dynamics={"every": 2, "p_burn": 0.3, "wind_to": "E",
                                                              "wind_speed": 0.0, "seed": 1, "flee": False})
N = 2  # the VectorEnv's size

# Per argument name, values that must be refused: of a wrong type, out of range, or unknown.
BAD = {
    "scenario": [12, None, {}, {"format": "farlab-scenario/1"}],
    "seed": [-1, 2**64, 1.5, "1", True],
    "render_mode": ["human", 5],
    "render_size": [10, (10, 100), (100, 10**5), ("a", 100), (100, 100, 100), None],
    "n": [0, 2**40, "2", 2.0, True, None],
    "copy": [1, "yes", None],
    "reward": ["vectors", 5, None],
    "options": [5, [1]],
    "action": [5, -1, 2**70, "X", "", "NE", 1.5, None, True, [0]],
    "actions": [7, None, 1.5, [7], "ESX", [0, "Q"], [True, 0], np.zeros(N), np.zeros((N, 1), np.int64),
                np.array([9] * N)],
    "planner": [5, None],
    "path": [5, None, ["a"]],
    "trajectory": [5, None, {}, {"format": "farlab-trajectory/1"}],
    "name": [5],
    "preset": [5, "fast"],
    "values": [[1], "episodes=5"],
    "episodes": [-1, 1.5, "10", 2**40],
    "seconds": [-1, "1", None],
    "env": [5, None, "env"],
    "pois": ["16", 1.5, 2**40, True, 5],
    "size": ["5x5", 5, (1, 2, 3), (2**40, 5), ("a", 5)],
    "fires": ["1", 1.5, 2**40],
    "obstacles": ["1", 1.5, 2**40],
    "every": ["5", 0, 2**40],
    "p_burn": ["0.3", 1.5, True],
    "wind_to": [5, "up"],
    "wind_speed": ["5", -1],
    "fire_seed": [-1, 1.5],
    "dynamic": [1, "yes"],
    "flee": [1, "yes"],
    "observations": [1, "yes"],
    "env_or_scenario": [12, None, {}, GOOD, farlab.Env(GOOD)],
    "members": [0, 10001, 1.5, "10", True, None],
    "ticks": [0, 1001, 1.5, "3", None],
    "fleet": [0, 9, "2", 1.5, True],
    "fields": [0, 2**40, "2", 1.5, True, None],
    "exact_limit": [0, 21, "5", 1.5, True, None],
}
# Where the same name means something else, and values only one callable refuses.
BAD_FOR = {
    ("Planner", "name"): [5, None, "sarsa"],
    ("generate", "preset"): [5, "forest9"],
    ("Env.reset", "options"): [5, [1], {"fire_seed": 1}, {"bogus": 1}],
    ("VectorEnv.call", "name"): [5, None, "nosuch", "_metrics"],
    ("VectorEnv.get_attr", "name"): [5, None, "nosuch"],
    # A fleet of one's joint actions are rows of one: (N, 1) is good there.
    ("replay_fleet", "actions"): [7, None, 1.5, "ES", [7], [[0], "Q"], [[True]], np.zeros(N), np.array([[9]] * N),
                                  np.zeros((N, 2), np.int64)],
}
# Messages that may name an argument by another word too: the registry's "unknown planner 'sarsa'".
NAMED_AS = {("Planner", "name"): ("name", "planner"),
            ("forecast", "env_or_scenario"): ("env_or_scenario", "scenario")}
# An unknown attribute is an AttributeError, as Gymnasium's vector environments raise.
RAISES_FOR = {("VectorEnv.call", "name"): (TypeError, AttributeError),
              ("VectorEnv.get_attr", "name"): (TypeError, AttributeError)}


@pytest.fixture
def files(tmp_path):
    scenario_path, trajectory_path = tmp_path / "field.json", tmp_path / "trajectory.json"
    farlab.write_scenario(scenario_path, GOOD)
    env = farlab.Env(GOOD)
    env.step(farlab.E)
    farlab.write_trajectory(trajectory_path, env.trajectory())
    return {"read_scenario": scenario_path, "read_trajectory": trajectory_path,
            "write_scenario": tmp_path / "out.json", "write_trajectory": tmp_path / "out.json",
            "trajectory": env.trajectory()}


def good_arguments(callable_name, files):
    """Values each argument may take, for the callable named (as in BAD_FOR)."""
    good = {"scenario": GOOD, "seed": 0, "render_mode": None, "render_size": (64, 64), "n": N, "copy": True, "reward": "scalar",
            "options": None, "action": "E", "planner": "python", "name": None, "preset": "forest8",
            "values": None, "episodes": 1, "seconds": 0, "env": farlab.Env(GOOD), "pois": None, "size": None,
            "fires": None, "obstacles": None, "every": None, "p_burn": None, "wind_to": None, "wind_speed": None,
            "fire_seed": None, "dynamic": False, "flee": False, "observations": False,
            "actions": ["E"] * N if callable_name == "VectorEnv.step" else [["E"], ["S"]]
            if callable_name == "replay_fleet" else "ES", "fleet": None,
            "trajectory": files["trajectory"], "path": files.get(callable_name), "env_or_scenario": SPREADING,
            "members": 10, "ticks": 3, "fields": 1, "exact_limit": 18}
    if callable_name == "Planner":
        good.update(name="qlearning", preset="")
    if callable_name.startswith("VectorEnv."):
        good.update(name="metrics")
    return good


def farlabs_methods(cls):
    """The public methods of a class that farlab defines (its C++ side's included), not Gymnasium's."""
    for name, _ in inspect.getmembers(cls, inspect.isroutine):
        owner = next(c for c in cls.__mro__ if name in vars(c))
        if not name.startswith("_") and owner.__module__.startswith("farlab"):
            yield name


def public_callables():
    """(name, a maker of the callable) for every public function, class and method of farlab, found by
    walking farlab.__all__ and the public classes' methods. A function of the C++ side exported as it is
    has no Python signature, so that parameters() below fails on it."""
    makers = {"Env": lambda: farlab.Env(GOOD), "VectorEnv": lambda: farlab.VectorEnv(GOOD, N),
              "Planner": lambda: farlab.Planner("qlearning", GOOD)}
    out = {}
    for name in farlab.__all__:
        value = getattr(farlab, name)
        if inspect.isclass(value) and issubclass(value, BaseException) or not callable(value):
            continue
        out[name] = lambda value=value: value
        if inspect.isclass(value):
            for method in farlabs_methods(value):
                out[f"{name}.{method}"] = lambda name=name, method=method: getattr(makers[name](), method)
    return out


CALLABLES = public_callables()


def parameters(call):
    """The named parameters of a public callable: Python's own signature, which a pybind11 function lacks."""
    return [p for p in inspect.signature(call).parameters.values()
            if p.kind not in (p.VAR_POSITIONAL, p.VAR_KEYWORD)]


def call_with(call, arguments, **extra):
    positional = [arguments[p.name] for p in parameters(call) if p.kind == p.POSITIONAL_OR_KEYWORD]
    keywords = {p.name: arguments[p.name] for p in parameters(call) if p.kind == p.KEYWORD_ONLY}
    return call(*positional, **keywords, **extra)


def test_the_walk_reaches_the_whole_api():
    assert {"generate", "replay", "replay_fleet", "read_scenario", "Env", "Env.step", "Env.reset", "Env.trajectory", "VectorEnv",
            "VectorEnv.step", "VectorEnv.call", "VectorEnv.get_attr", "Planner", "Planner.train",
            "Planner.act"} <= set(CALLABLES)
    for name, make in CALLABLES.items():
        for p in parameters(make()):
            assert (name, p.name) in BAD_FOR or p.name in BAD, f"{name}: no bad values for {p.name}"


@pytest.mark.parametrize("name", sorted(CALLABLES))
def test_bad_arguments_raise_one_line_naming_the_argument(name, files):
    for p in parameters(CALLABLES[name]()):
        for bad in BAD_FOR.get((name, p.name), BAD.get(p.name)):
            arguments = dict(good_arguments(name, files), **{p.name: bad})
            with pytest.raises(RAISES_FOR.get((name, p.name), (TypeError, ValueError))) as error:
                call_with(CALLABLES[name](), arguments)
            message = str(error.value)
            context = (name, p.name, bad, message)
            assert "\n" not in message, context
            assert any(word in message for word in NAMED_AS.get((name, p.name), (p.name,))), context


@pytest.mark.parametrize("name", sorted(CALLABLES))
def test_unknown_and_missing_arguments_raise_one_line(name, files):
    call = CALLABLES[name]()
    with pytest.raises(TypeError) as error:
        call_with(call, good_arguments(name, files), bogus=1)
    assert "\n" not in str(error.value) and "bogus" in str(error.value)
    required = [p.name for p in parameters(call) if p.default is p.empty]
    if required:
        with pytest.raises(TypeError) as error:
            call()
        assert "\n" not in str(error.value) and required[0] in str(error.value)


def test_generate_and_planner_refuse_negative_seeds_in_one_line():
    """The issue's own two cases: seeds are unsigned 64-bit integers."""
    for call in (lambda: farlab.generate(preset="forest8", seed=-1), lambda: farlab.Planner("oracle", GOOD, seed=-1)):
        with pytest.raises(ValueError, match=r"^seed: -1 is outside 0..2\*\*64-1$"):
            call()
