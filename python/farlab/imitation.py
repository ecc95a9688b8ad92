"""The generalist's training data (docs/generalist.md), for generalists of one's own."""

from . import _farlab


def imitation_batch(fields, seed=1, exact_limit=18):
    """Draws `fields` training fields as farlab-headless train-generalist --seed SEED draws them (squares of
    side 6 to 12, 4 to 24 PoIs, the presets' densities) and plans each with the exact oracle. At every PoI
    choice along its route (a decision) each candidate next target is a row of features. Returns a dict:
    scenarios (the drawn fields, in the scenario format), feature_names, features (rows x 14 float64),
    decision (per row: its decision), chosen (per decision: the row, counted within the decision, that the
    oracle took) and field (per decision: its field). Fields whose oracle would search more than
    `exact_limit` candidates give no decisions. A softmax over each decision's rows is the policy the shipped
    model learns."""
    return _farlab.imitation_batch(fields, seed, exact_limit)
