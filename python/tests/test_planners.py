"""The planners by name, from Python."""

import json

import farlab


def test_the_registry_lists_every_planner():
    names = [p["name"] for p in farlab.planners()]
    assert names == ["qlearning", "ddqn", "a2c", "ga", "oracle", "mpc", "generalist"]
    assert all(p["presets"] for p in farlab.planners())


def test_every_preset_says_what_it_adds():
    for p in farlab.planners():
        assert sorted(p["preset_descriptions"]) == sorted(p["presets"])
        assert all(p["preset_descriptions"].values()), p["name"]
    assert "polish" in farlab.planners()[0]["preset_descriptions"]["tuned"]


def test_qlearning_learns_the_small_field_and_flies_it_greedily(small, tmp_path, headless):
    planner = farlab.Planner("qlearning", small, seed=1)
    assert planner.train(episodes=3000) == 3000 and planner.episodes_trained == 3000
    metrics = planner.metrics()
    assert metrics["coverage"] == 1.0 and metrics["returned"] is True
    actions = planner.greedy_actions()
    assert farlab.replay(small, actions)["metrics"] == metrics

    env = farlab.Env(small)  # act() in the environment's state follows the same greedy episode
    flown = []
    while not env.done:
        flown.append(planner.act(env))
        env.step(flown[-1])
    assert flown == actions and env.metrics() == metrics

    path = tmp_path / "q.json"
    farlab.write_trajectory(path, planner.trajectory())
    assert json.loads(path.read_text())["planner"] == "qlearning"
    assert headless("evaluate", "--trajectory", path).returncode == 0


def test_the_same_seed_gives_the_same_planner(small):
    runs = []
    for seed in (4, 4, 5):
        planner = farlab.Planner("qlearning", small, seed=seed, preset="paper", values={"episodes": 400})
        planner.train()
        runs.append((planner.greedy_actions(), planner.metrics()))
    assert runs[0] == runs[1]
    assert planner.parameters["episodes"] == 400


def test_the_oracle_is_the_ceiling(forest8):
    oracle = farlab.Planner("oracle", forest8)
    oracle.train()
    assert oracle.metrics()["coverage"] == 1.0
    assert oracle.name == "oracle"


def test_imitation_batch_gives_the_oracles_choices_on_the_fields_train_generalist_draws():
    batch = farlab.imitation_batch(4, seed=1)
    assert len(batch["scenarios"]) == 4 and len(batch["feature_names"]) == 14
    features, decision, chosen = batch["features"], batch["decision"], batch["chosen"]
    assert features.shape == (len(decision), 14) and len(chosen) == len(batch["field"]) > 0
    rows = [int((decision == d).sum()) for d in range(len(chosen))]
    assert all(0 <= c < n for c, n in zip(chosen, rows)) and min(rows) >= 2
    # Every decision ends with home (is_home is the last row's flag), and the draw is the seed's.
    is_home = batch["feature_names"].index("is_home")
    assert all(features[decision == d][-1, is_home] == 1.0 for d in range(len(chosen)))
    assert farlab.imitation_batch(4, seed=1)["scenarios"] == batch["scenarios"]
    assert farlab.imitation_batch(4, seed=2)["scenarios"] != batch["scenarios"]
