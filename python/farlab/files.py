"""Scenario and trajectory files, replay, generation and the presets (SPEC sections 1, 5 and 7)."""

from . import _farlab


def read_scenario(path):
    """Reads and checks a scenario file; returns it as a dict in the scenario format (params in full)."""
    return _farlab.read_scenario(path)


def write_scenario(path, scenario):
    """Checks a scenario (a dict or a path) and writes it atomically."""
    _farlab.write_scenario(path, scenario)


def read_trajectory(path):
    """Reads and checks a trajectory file; returns it as a dict in the trajectory format."""
    return _farlab.read_trajectory(path)


def write_trajectory(path, trajectory):
    """Checks a trajectory (a dict or a path) and writes it atomically."""
    _farlab.write_trajectory(path, trajectory)


def check_trajectory(trajectory):
    """Replays a trajectory (a dict or a path) on its scenario, as farlab-headless evaluate does: where its
    cells and metrics disagree with the replay, one line each (empty: it checks out)."""
    return _farlab.check_trajectory(trajectory)


def replay(scenario, actions, *, observations=False):
    """Replays actions from the start by the sim in C++, stopping where the episode ends: the cells, each
    step's reward, event and reward part, and the metrics. `actions` as a trajectory file gives them
    (read_trajectory(p)["actions"]), a str of letters ("ESWNL"), or ints 0..4. With observations=True also
    the observation of every state as sim writes it, float32 (steps + 1, 7 * width * height + 1): the
    planes, then the battery."""
    return _farlab.replay(scenario, actions, observations)


def replay_fleet(scenario, actions, *, fleet=None):
    """Replays a fleet's joint actions (SPEC section 10) from the start by the sim in C++, stopping where no UAV
    flies: `actions` one entry per joint step, each K actions (ints 0..4 or letters; a done UAV's entry is read
    by no one). Returns per joint step the K cells (the start first), the K rewards and events (None for a UAV
    done flying), and the fleet's metrics (with landed and uavs, per UAV). `fleet`=K flies K UAVs whatever
    the scenario says (as Env's fleet does)."""
    return _farlab.replay_fleet(scenario, actions, fleet)


def generate(*, preset=None, pois=None, size=None, fires=None, obstacles=None, seed=0, name=None, dynamic=False,
             every=None, p_burn=None, wind_to=None, wind_speed=None, fire_seed=None, flee=False):
    """Draws a random scenario from a seed (SPEC section 1), as farlab-headless generate: a preset's row
    (preset="forest8", pois=16) or any size (size=(10, 7), pois=5, fires=3, obstacles=2). Any of dynamic=True,
    every, p_burn, wind_to ("N", "NE", ...), wind_speed, fire_seed (default: seed) or flee=True makes the fire
    spread (SPEC section 7), as generate's --dynamic, --every, --p-burn, ... do."""
    return _farlab.generate(preset, pois, size, fires, obstacles, seed, name, dynamic, every, p_burn, wind_to,
                            wind_speed, fire_seed, flee)


def presets():
    """The paper's presets: side and (PoIs, fires, obstacles) rows, hardest first."""
    return _farlab.presets()
