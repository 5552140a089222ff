"""The hint scorer's search: greedy+'s tunable constants, the search vector, the
cross-entropy step, and checkpoints that carry the constants."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from robosched.aliswc.expert import training_seeds
from robosched.aliswc.hints import action_hints, hint_scorer
from robosched.aliswc.model import ModelConfig
from robosched.aliswc.search import (
    SEARCHED,
    constants_of,
    propose,
    scorer_task,
    update,
    vector_of,
)
from robosched.env import RoboschedEnv
from robosched.generate import generate_instance, tier_seeds
from robosched.methods.greedyplus import GreedyPlus
from robosched.run import run_episode

TUNED = {
    "lead": 0.03,
    "eps": 0.02,
    "need_power": 1.3,
    "useful_power": 0.8,
    "time_power": 1.1,
    "fill_power": 0.5,
    "distance_power": 1.4,
    "depot_lookahead": 0.5,
    "supply": 0.8,
    "rivalry": 1.5,
}


def test_the_defaults_are_greedy_plus_itself():
    """x = 0 maps to greedy+'s defaults, which play the same episode as a plain GreedyPlus()."""
    inst = generate_instance(tier_seeds()[0], "2", ltl=True)
    zero = GreedyPlus(**constants_of(np.zeros(len(SEARCHED))))
    assert run_episode(inst, zero).makespan == run_episode(inst, GreedyPlus()).makespan
    assert repr(GreedyPlus()) == "GreedyPlus()"
    assert GreedyPlus(**TUNED).constants() == {**GreedyPlus.DEFAULTS, **TUNED}


@settings(max_examples=60, deadline=None)
@given(
    st.lists(st.floats(-1.0, 1.0), min_size=len(SEARCHED), max_size=len(SEARCHED)),
)
def test_vector_and_constants_invert_each_other(x):
    """Wherever the map is one-to-one (powers >= 0, look-ahead and coordination on), vector_of
    undoes constants_of, and every vector gives constants GreedyPlus accepts."""
    x = np.array(x)
    c = constants_of(x)
    GreedyPlus(**c)
    for name in ("depot_lookahead", "supply", "rivalry"):  # clipped at 0: one-to-one above
        x[SEARCHED.index(name)] = abs(x[SEARCHED.index(name)])
    np.testing.assert_allclose(vector_of(constants_of(x)), x, atol=1e-12)


@pytest.mark.parametrize("tier", ["1", "3"])
def test_tuned_ranking_puts_the_tuned_choice_first(tier):
    """With every tunable constant moved (the depot look-ahead on), ``ranked()`` still starts
    with the action ``__call__`` takes, and the hints mark that action 1: the network reads
    the same choice the scorer plays."""
    policy = GreedyPlus(**TUNED)
    env = RoboschedEnv(instance=generate_instance(training_seeds(40, 1)[0], tier))
    env.reset()
    kw = dict(max_depots=env.max_depots, max_tasks=env.max_tasks)
    empty_moves = checked = 0
    done = False
    while not done:
        sim, r, mask = env.sim, env.robot, env.sim.mask
        choice = policy(sim, r, mask)
        assert policy.ranked(sim, r, mask)[0] == choice
        if len(mask.actions()) > 1:
            hint = action_hints(sim, r, mask, scorer=tuple(TUNED.items()), **kw)
            assert hint[env.encode_action(choice)] == 1.0
            checked += 1
            empty_moves += mask.move > 0 and sim.cargo(r)[1] == 0
        _, _, done, _, _ = env.step(env.encode_action(choice))
    assert checked > 10 and empty_moves > 0
    assert env.sim.result().success


def test_the_depot_look_ahead_changes_where_empty_robots_go():
    """A look-ahead above 0 plays a different episode from the nearest-depot rule somewhere
    among a few instances (the option is not inert)."""
    seeds = training_seeds(50, 6)
    plain = [run_episode(generate_instance(s, "2"), GreedyPlus()).makespan for s in seeds]
    ahead = [
        run_episode(generate_instance(s, "2"), GreedyPlus(depot_lookahead=1.0)).makespan
        for s in seeds
    ]
    assert plain != ahead


def test_bad_constants_are_refused_with_their_name():
    for bad, match in [
        ({"need_power": -1.0}, "need_power"),
        ({"depot_lookahead": float("nan")}, "depot_lookahead"),
        ({"fill_power": True}, "fill_power"),
    ]:
        with pytest.raises(ValueError, match=match):
            GreedyPlus(**bad)
    GreedyPlus(fill_power=-0.5)  # the one that may be negative
    with pytest.raises(ValueError, match="entries"):
        constants_of([0.0])
    with pytest.raises(ValueError, match="not searched"):
        vector_of({"urgency": 2.0})


def test_propose_draws_antithetic_pairs_around_the_mean():
    rng = np.random.default_rng(0)
    mean, std = np.full(len(SEARCHED), 0.1), np.full(len(SEARCHED), 0.3)
    c = propose(mean, std, pairs=4, rng=rng)
    assert c.shape == (10, len(SEARCHED))
    assert (c[0] == 0).all() and (c[1] == mean).all()
    np.testing.assert_allclose((c[2:6] + c[6:10]) / 2, np.tile(mean, (4, 1)))
    with pytest.raises(ValueError, match="pairs"):
        propose(mean, std, pairs=0, rng=rng)


@settings(max_examples=40, deadline=None)
@given(st.integers(0, 2**31), st.integers(1, 6), st.floats(0.0, 0.9))
def test_update_moves_toward_the_elite(seed, elite, smoothing):
    """The new mean lies between the old one and the elite's mean, in the ratio ``smoothing``;
    the spread never drops below its floor; lower scores are the better ones."""
    rng = np.random.default_rng(seed)
    n = len(SEARCHED)
    mean, std = rng.normal(size=n), np.full(n, 0.5)
    cands = rng.normal(size=(8, n))
    scores = rng.random(8)
    m, s = update(mean, std, cands, scores, elite=elite, smoothing=smoothing, min_std=0.05)
    best = cands[np.argsort(scores, kind="stable")[:elite]]
    np.testing.assert_allclose(m, smoothing * mean + (1 - smoothing) * best.mean(axis=0))
    assert (s >= 0.05).all()


def test_update_refuses_bad_arguments():
    n = len(SEARCHED)
    with pytest.raises(ValueError, match="elite"):
        update(np.zeros(n), np.ones(n), np.zeros((3, n)), [1, 2, 3], elite=4)
    with pytest.raises(ValueError, match="smoothing"):
        update(np.zeros(n), np.ones(n), np.zeros((3, n)), [1, 2, 3], elite=1, smoothing=1.0)


def test_scorer_task_plays_the_constants_it_is_given():
    seeds = training_seeds(60, 2)
    out = scorer_task({"index": 3, "constants": TUNED, "seeds": seeds, "tier": "1"})
    assert out["index"] == 3
    want = [run_episode(generate_instance(s, "1"), GreedyPlus(**TUNED)).makespan for s in seeds]
    assert out["makespans"] == want


def test_model_config_carries_the_scorer_through_json():
    cfg = ModelConfig(scorer=tuple(TUNED.items()))
    back = ModelConfig.from_dict(cfg.to_dict())
    assert back == cfg and dict(back.scorer) == TUNED
    assert hint_scorer(back.scorer) is hint_scorer(cfg.scorer)  # one shared scorer
    assert ModelConfig.from_dict({**ModelConfig().to_dict(), "scorer": {}}).scorer == ()
    with pytest.raises(ValueError, match="scorer"):
        ModelConfig(scorer=(("speed", 2.0),))


def test_repeated_candidates_are_played_once():
    """The training phase plays each distinct candidate once and gives repeated ones the same
    makespans (generation 0's mean is greedy+ itself)."""
    from robosched.aliswc.training.scorer_search import scorer_makespans

    class Counting:
        def __init__(self):
            self.tasks = []

        def map(self, tasks):
            self.tasks = tasks
            return map(scorer_task, tasks)

    n = len(SEARCHED)
    cands = np.vstack([np.zeros(n), np.zeros(n), np.full(n, 0.1), np.zeros(n)])
    seeds = training_seeds(60, 2)
    ex = Counting()
    out = scorer_makespans(ex, cands, seeds, "1")
    assert len(ex.tasks) == 2
    for row, c in zip(out, cands, strict=True):
        task = {"index": 0, "constants": constants_of(c), "seeds": seeds, "tier": "1"}
        assert row.tolist() == scorer_task(task)["makespans"]


def test_a_search_state_of_another_length_is_refused_with_what_to_do(tmp_path):
    """A run whose state holds a search over fewer constants (from before the coordination
    terms) is not resumed with a wrong vector: the error names both lengths and a new run dir."""
    from types import SimpleNamespace

    from robosched.aliswc.train import TrainConfig
    from robosched.aliswc.training.scorer_search import search_scorer

    run = SimpleNamespace(
        cfg=TrainConfig(run_dir=str(tmp_path)),
        dir=tmp_path,
        state={"search": {"generation": 3, "mean": [0.0] * 8, "std": [0.2] * 8, "track": []}},
    )
    with pytest.raises(ValueError, match=rf"over 8 constants.*searches {len(SEARCHED)}.*run-dir"):
        search_scorer(None, run, None)  # type: ignore[arg-type]
