"""Tests of ltlshield.lookahead on toy worlds: its answers against brute-force enumeration, its
options, model forms, errors and memo."""

from __future__ import annotations

import copy
import pickle

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from ltlshield import Shield, ShieldError, check_spec, classify
from ltlshield.lookahead import (
    LOOKAHEAD,
    Answer,
    EnvCopies,
    Lookahead,
    Outcome,
    WorldModel,
    WorldModelError,
)
from tests.strategies import events, formulas

ACTIONS = (0, 1, 2)
WORLDS = range(5)

clause_lists = st.lists(
    formulas(max_leaves=6).filter(lambda f: classify(f).satisfiable), min_size=1, max_size=3
).filter(lambda cs: check_spec(cs, exclusive=False).consistent)

# a toy world: world -> action -> (event, next world, done); an action left out is not offered
toy_outcomes = st.tuples(
    events(), st.sampled_from(list(WORLDS)), st.sampled_from([False, False, True])
)
tables = st.fixed_dictionaries(
    {w: st.dictionaries(st.sampled_from(ACTIONS), toy_outcomes, min_size=1) for w in WORLDS}
)
full_tables = st.fixed_dictionaries(
    {w: st.fixed_dictionaries({a: toy_outcomes for a in ACTIONS}) for w in WORLDS}
)


def toy_model(table):
    return WorldModel(lambda w: {a: Outcome(*o) for a, o in table[w].items()})


def brute_reach(shield, table, s, w, remaining):
    """The longest run (capped at ``remaining``) of actions from world ``w`` after which the
    shield state is never dead, an episode that ends with every clause satisfied counting as
    ``remaining`` (plain enumeration, no memo)."""
    if remaining == 0:
        return 0
    best = 0
    for event, after, done in table[w].values():
        nxt = shield.successor(s, event)
        if shield.dead(nxt):
            continue
        if done:
            if shield.satisfied(nxt):
                return remaining
            continue
        best = max(best, 1 + brute_reach(shield, table, nxt, after, remaining - 1))
    return best


def brute_answers(shield, table, s, w, depth):
    """(action, allowed, reach) by enumerating every action sequence of at most depth + 1."""
    out = []
    for action in ACTIONS:
        if action not in table[w]:
            continue
        event, after, done = table[w][action]
        nxt = shield.successor(s, event)
        if shield.dead(nxt):
            out.append((action, False, None))
            continue
        if depth == 0:
            reach = 0
        elif done:
            reach = depth if shield.satisfied(nxt) else 0
        else:
            reach = brute_reach(shield, table, nxt, after, depth)
        out.append((action, reach == depth, reach))
    return out


@settings(max_examples=150, deadline=None)
@given(clause_lists, tables, st.integers(0, 3), st.integers(0, 2**16))
def test_answers_match_brute_force_enumeration(clauses, table, depth, seed):
    """On a toy world, along a random walk of one Lookahead (its memo kept between calls), every
    action's allowed and reach are what enumerating every action sequence gives."""
    shield = Shield(clauses)
    look = Lookahead(shield, toy_model(table), depth=depth, actions=ACTIONS)
    rng = np.random.default_rng(seed)
    s, w = shield.state, 0
    for _ in range(4):
        got = [(a.action, a.allowed, a.reach) for a in look.decide(w, state=s)]
        assert got == brute_answers(shield, table, s, w, depth)
        mask = look.mask(w, state=s)
        assert mask.tolist() == [any(a == b and ok for b, ok, _ in got) for a in ACTIONS]
        event, w, done = table[w][int(rng.choice(sorted(table[w])))]
        s = shield.successor(s, event)
        if done or shield.dead(s):
            break


class TableEnv:
    """A toy world as an object with ``step``, for EnvCopies: ``w`` is the world."""

    def __init__(self, table, w):
        self.table, self.w = table, w

    def step(self, action):
        _, self.w, done = self.table[self.w][action]
        return self.w, 0.0, done, False, {}


@settings(max_examples=60, deadline=None)
@given(clause_lists, full_tables)
def test_both_model_forms_match_brute_force(clauses, table):
    """On toy worlds that offer every action, deep copies of an env (memoised by a key, and
    not) answer as the world model does and as enumerating every action sequence does."""
    shield = Shield(clauses)

    def label(env, action):
        return env.table[env.w][action][0]

    looks = [
        Lookahead(shield, model, depth=2, actions=ACTIONS)
        for model in (
            toy_model(table),
            EnvCopies(label, key=lambda env: env.w),
            EnvCopies(label),
        )
    ]
    for w in WORLDS:
        want = brute_answers(shield, table, shield.state, w, 2)
        worlds = (w, TableEnv(table, w), TableEnv(table, w))
        for look, world in zip(looks, worlds, strict=True):
            assert [(a.action, a.allowed, a.reach) for a in look.decide(world)] == want


@settings(max_examples=60, deadline=None)
@given(clause_lists, tables)
def test_depth_zero_is_the_shields_answer(clauses, table):
    """At depth 0 an action is allowed iff the shield allows its event."""
    shield = Shield(clauses)
    look = Lookahead(shield, toy_model(table), depth=0, actions=ACTIONS)
    for w in WORLDS:
        for answer in look.decide(w):
            assert (
                answer.allowed == answer.shield_allows == shield.allows(table[w][answer.action][0])
            )


def test_deeper_search_blocks_only_more():
    """A deadline the world cannot meet is seen only from the depth that reaches it: the corridor
    key at 0, door at 3, the door must open within 2 steps of the pickup."""
    shield = Shield(["G(pick -> (X open | X X open))"])

    def outcomes(cell):
        use = "pick" if cell == 0 else "open" if cell == 3 else ""
        return {"left": ("", max(cell - 1, 0), False), "right": ("", min(cell + 1, 3), False),
                "use": (use, cell, False)}  # fmt: skip

    looks = [
        Lookahead(shield, WorldModel(outcomes), depth=k, actions=["left", "right", "use"])
        for k in range(4)
    ]
    assert [look.mask(0).tolist() for look in looks] == [
        [True, True, True],
        [True, True, True],
        [True, True, False],
        [True, True, False],
    ]
    assert [a.reach for a in looks[3].decide(0)] == [3, 3, 1]


def test_an_episode_that_ends_unsatisfied_is_blocked():
    """An action after which the episode ends with a clause unmet is blocked at depth >= 1, and
    one after which it ends with every clause met is allowed at any depth."""
    shield = Shield(["F goal"])
    model = WorldModel(lambda w: {"quit": ("", w, True), "win": ("goal", w, True)})
    for k, quit_ok in [(0, True), (1, False), (5, False)]:
        look = Lookahead(shield, model, depth=k, actions=["quit", "win"])
        assert look.mask(0).tolist() == [quit_ok, True]


def test_a_loop_satisfies_any_depth():
    """A world that can loop without a dead end allows its actions at any depth, quickly: the
    loop prune and the memo keep the search to the few (state, world) pairs there are."""
    shield = Shield(["G(a -> X b)"])
    model = WorldModel(lambda w: {0: ("a", 1 - w, False), 1: ("b", 1 - w, False)})
    look = Lookahead(shield, model, depth=500, actions=[0, 1])
    assert look.mask(0).tolist() == [True, True]
    assert [a.reach for a in look.decide(1)] == [500, 500]


def test_marker_is_one_value():
    """LOOKAHEAD survives copies and pickling as itself, and reads as its name."""
    assert copy.deepcopy(LOOKAHEAD) is LOOKAHEAD and copy.copy(LOOKAHEAD) is LOOKAHEAD
    assert pickle.loads(pickle.dumps(LOOKAHEAD)) is LOOKAHEAD
    assert repr((LOOKAHEAD,)) == "(LOOKAHEAD,)"


def test_answer_and_outcome_are_values():
    """Outcome coerces numpy bools and rejects other done values; Answer is frozen."""
    assert Outcome("a", 1, np.bool_(True)).done is True
    with pytest.raises(TypeError, match=r"^Outcome.done must be a bool, got 1$"):
        Outcome("a", 1, 1)
    answer = Answer(0, "", True, True, 0, False)
    with pytest.raises(AttributeError):
        answer.allowed = False  # type: ignore[misc]


SHIELD = Shield(["G !a"])
GOOD = WorldModel(lambda w: {0: ("", w, False)})


@pytest.mark.parametrize(
    ("args", "kwargs", "error", "message"),
    [
        ((SHIELD, GOOD), {"depth": -1, "actions": [0]}, ValueError,
         "depth must be an int >= 0, got -1"),
        ((SHIELD, GOOD), {"depth": True, "actions": [0]}, ValueError,
         "depth must be an int >= 0, got True"),
        ((SHIELD, GOOD), {"depth": 1, "actions": [0], "cache_size": 0}, ValueError,
         "cache_size must be an int >= 1, got 0"),
        ((SHIELD, GOOD), {"depth": 1, "actions": []}, ValueError,
         "actions must name at least one action"),
        ((SHIELD, GOOD), {"depth": 1, "actions": [0, 0]}, ValueError,
         "actions must be distinct, got [0, 0]"),
        ((SHIELD, GOOD), {"depth": 1, "actions": [[0]]}, ValueError,
         "actions must be hashable: unhashable type: 'list'"),
        ((SHIELD, "model"), {"depth": 1, "actions": [0]}, TypeError,
         "model must be a WorldModel or EnvCopies, got 'model'"),
        (("G !a", GOOD), {"depth": 1, "actions": [0]}, TypeError,
         "shield must be a Shield, got 'G !a'"),
    ],
)  # fmt: skip
def test_rejects_bad_options(args, kwargs, error, message):
    """Bad options are rejected with a message naming the option."""
    with pytest.raises(error) as caught:
        Lookahead(*args, **kwargs)
    assert str(caught.value) == message


@pytest.mark.parametrize(
    ("make", "message"),
    [
        (lambda: WorldModel(3), "outcomes must be callable as outcomes(world), got 3"),
        (lambda: WorldModel(len, world_of=3), "world_of must be callable as world_of(env), got 3"),
        (lambda: EnvCopies(None), "label must be callable as label(env, action), got None"),
        (lambda: EnvCopies(len, key="k"), "key must be callable as key(env), got 'k'"),
    ],
)
def test_models_reject_non_callables(make, message):
    """A model's callbacks must be callable."""
    with pytest.raises(TypeError) as caught:
        make()
    assert str(caught.value) == message


@pytest.mark.parametrize(
    ("outcomes", "world", "message"),
    [
        (lambda w: {5: ("", w, False)}, 0,
         "outcomes(world) answered action 5, which is not one of the declared actions [0, 1] "
         "(world 0)"),
        (lambda w: [("", w, False)], 0,
         "outcomes(world) must return a mapping from actions to outcomes, got [('', 0, False)] "
         "for world 0"),
        (lambda w: {0: ("", w)}, 0,
         "outcomes(world)[0] must be an Outcome or an (event, world, done) tuple, got ('', 0) "
         "(world 0)"),
        (lambda w: {0: ("", w, "no")}, 0,
         "outcomes(world)[0]: Outcome.done must be a bool, got 'no' (world 0)"),
        (lambda w: {0: ("", w, False)}, [0],
         "a WorldModel's world must be hashable, got [0]: use a tuple or a frozen dataclass"),
    ],
)  # fmt: skip
def test_bad_model_answers_are_world_model_errors(outcomes, world, message):
    """A model that answers an undeclared action, a malformed outcome or an unhashable world
    raises WorldModelError (a ShieldError) saying which."""
    look = Lookahead(SHIELD, WorldModel(outcomes), depth=2, actions=[0, 1])
    with pytest.raises(WorldModelError) as caught:
        look.decide(world)
    assert str(caught.value) == message
    assert isinstance(caught.value, ShieldError)


class Counter:
    """A tiny environment for EnvCopies: ``step`` adds the action to ``n``."""

    def __init__(self, result_size=5):
        self.n = 0
        self.result_size = result_size

    def step(self, action):
        self.n += action
        return (self.n, 0.0, self.n >= 3, False, {})[: self.result_size]


def test_env_copies_step_copies_and_never_the_env():
    """EnvCopies steps deep copies (the env itself is untouched) and reads the label before the
    step; an episode that ends with F big unmet blocks the action that ends it."""
    shield = Shield(["F big"])
    look = Lookahead(
        shield,
        EnvCopies(lambda env, a: "big" if env.n + a >= 3 else "", key=lambda env: env.n),
        depth=2,
        actions=[0, 1, 2],
    )
    env = Counter()
    env.n = 1
    assert [(a.action, a.event, a.done, a.allowed) for a in look.decide(env)] == [
        (0, "", False, True),
        (1, "", False, True),
        (2, "big", True, True),
    ]
    assert env.n == 1
    blind = Lookahead(shield, EnvCopies(lambda env, a: ""), depth=1, actions=[0, 1, 2])
    assert blind.mask(env).tolist() == [True, True, False]  # 2 ends at n >= 3 without big


@pytest.mark.parametrize(
    ("model", "env", "message"),
    [
        (EnvCopies(lambda env, a: "", key=lambda env: [env.n]), Counter(),
         "EnvCopies.key must return a hashable value, got [0]"),
        (EnvCopies(lambda env, a: ""), Counter(result_size=4),
         "EnvCopies needs step(action) to return (obs, reward, terminated, truncated, info), "
         "got tuple of length 4"),
    ],
)  # fmt: skip
def test_env_copies_errors(model, env, message):
    """An unhashable key or a step that is not Gymnasium's 5-tuple is a WorldModelError."""
    with pytest.raises(WorldModelError) as caught:
        Lookahead(SHIELD, model, depth=1, actions=[0, 1]).decide(env)
    assert str(caught.value) == message


def test_cache_size_bounds_the_memo():
    """Past cache_size entries the memo starts over, and the answers stay the same."""
    shield = Shield(["G(a -> X X b)"])
    model = WorldModel(lambda w: {0: ("a", (w + 1) % 7, False), 1: ("b", (w + 3) % 7, False)})
    small = Lookahead(shield, model, depth=4, actions=[0, 1], cache_size=3)
    large = Lookahead(shield, model, depth=4, actions=[0, 1])
    for w in range(7):
        assert small.decide(w) == large.decide(w)
    assert len(small._memo) < len(large._memo)  # it did start over
