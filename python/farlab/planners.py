"""The planners by name (the C++ planner registry)."""

from . import _farlab


def planners():
    """The planners as dicts: name, description, presets (names; the first is the default) and
    preset_descriptions (preset name -> what the preset adds to the paper's algorithm)."""
    return _farlab.planners()


class Planner(_farlab.Planner):
    """A planner of one scenario, made by name (see planners())."""

    def __init__(self, name, scenario, seed=0, preset="", values=None):
        """The named planner with a preset's values ("": its default) and `values` (name -> value) set over
        them, each checked by its range as farlab-headless train --set NAME=VALUE is."""
        _farlab.Planner.__init__(self, name, scenario, seed, preset, {} if values is None else values)

    def train(self, episodes=0, seconds=0):
        """Trains for a budget (0 episodes: the preset's; 0 seconds: no limit); returns the episodes trained.
        May be called again to go on training; Ctrl-C stops it at the end of an episode, keeping what it
        learned, and then raises KeyboardInterrupt."""
        return self._train(episodes, seconds)

    def act(self, env):
        """The greedy action (an int) in the state of `env`, a farlab.Env of this planner's scenario."""
        return self._act(env)

    def greedy_actions(self):
        """The actions (ints) of the greedy episode from the start."""
        return self._greedy_actions()

    def trajectory(self):
        """The greedy episode as a trajectory file holds it."""
        return self._trajectory()

    def metrics(self):
        """The metrics of the greedy episode."""
        return self._metrics()
