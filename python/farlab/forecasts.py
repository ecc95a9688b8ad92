"""Forecasts of a spreading fire from the present (SPEC section 11)."""

from . import _farlab


def forecast(env_or_scenario, members=1000, ticks=30, seed=0):
    """The forecast from the present of a farlab.Env or from a scenario's start (a dict or a path), as
    farlab-headless forecast makes it: `members` continuations of the fire of now for `ticks` ticks,
    member j drawing from mix(seed ^ j), never the fire's own seed.

    Returns a dict: "ticks", the tick numbers to come (int, (ticks,)); "p_burning", the share of members
    in which each cell burns at each of them (float64, (ticks, height, width)), 1 for cells burning now;
    "pois", the PoIs waiting now (int, (waiting,)); "p_lost", the share in which each is lost by each tick
    (float64, (waiting, ticks)); "median_ignition", each cell's median tick of ignition (int, (height,
    width)), -1 where fewer than half the members burn it by the last tick; and "from_step", "from_tick",
    "members", "forecast_seed". The field's fire must spread (its scenario has dynamics)."""
    return _farlab.forecast(env_or_scenario, members, ticks, seed)
