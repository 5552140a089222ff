"""Tests of ltlshield.gym: the Gymnasium wrapper that masks the actions a shield blocks."""

from __future__ import annotations

import importlib
import importlib.util
import sys
import warnings
from pathlib import Path

import numpy as np
import pytest

from tests.scripts import script_module

gymnasium = pytest.importorskip("gymnasium")

from gymnasium.spaces import Discrete  # noqa: E402
from gymnasium.utils.env_checker import check_env  # noqa: E402
from hypothesis import given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

from ltlshield import Shield, ShieldError, UnknownAtomWarning, check_spec, classify  # noqa: E402
from ltlshield.gym import (  # noqa: E402
    AllActionsBlockedError,
    AllActionsBlockedWarning,
    BlockedActionError,
    ShieldWrapper,
)
from tests.strategies import formulas  # noqa: E402

EXAMPLE = Path(__file__).resolve().parents[1] / "examples" / "gridworld_shield.py"
ATOMS = ("a", "b", "c")
# after b, the next event must both contain a and not contain a: every action is then blocked
CONFLICT = ["G(b -> X a)", "G(b -> X !a)"]


class LetterEnv(gymnasium.Env):
    """Action ``start + k`` causes the event whose atoms are the set bits of ``k`` over a, b, c."""

    metadata = {"render_modes": []}  # noqa: RUF012

    def __init__(self, horizon: int = 8, start: int = 0) -> None:
        self.action_space = Discrete(8, start=start)
        self.observation_space = Discrete(horizon + 1)
        self.horizon = horizon
        self.t = 0

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        self.t = 0
        return self.t, {"base": True}

    def step(self, action):
        self.t += 1
        return self.t, float(self.np_random.random()), False, self.t >= self.horizon, {}


def letter(env: LetterEnv, action: int) -> list[str]:
    k = int(action) - int(env.action_space.start)
    return [name for i, name in enumerate(ATOMS) if k >> i & 1]


def masked_episode(env: ShieldWrapper, seed: int) -> list[dict]:
    """Play one episode choosing uniformly among allowed actions; the infos seen, in order."""
    rng = np.random.default_rng(seed)
    infos = []
    try:
        _, info = env.reset(seed=seed)
        infos.append(info)
        done = False
        while not done:
            action = env.action_space.start + int(rng.choice(np.flatnonzero(env.action_masks())))
            _, _, terminated, truncated, info = env.step(action)
            infos.append(info)
            done = terminated or truncated
    except AllActionsBlockedError:
        pass  # the clauses conflict here; the shield does not search their product
    return infos


@pytest.fixture(scope="module")
def example():
    with script_module(EXAMPLE, "gridworld_shield") as module:
        yield module


# the shield refuses unsatisfiable clauses at add(), so draw satisfiable ones
clause_lists = st.lists(
    formulas(max_leaves=6).filter(lambda f: classify(f).satisfiable), min_size=1, max_size=3
).filter(lambda cs: check_spec(cs, exclusive=False).consistent)  # else Shield() refuses them


@settings(max_examples=40, deadline=None)
@given(clause_lists, st.integers(0, 2**16), st.sampled_from([0, -3]))
def test_mask_matches_shield_allows(clauses, seed, start):
    """At every state, mask[i] is Shield.allows of action i's label, on an independent shield."""
    env = ShieldWrapper(LetterEnv(start=start), clauses, letter)
    reference = Shield(clauses)
    actions = range(start, start + 8)
    rng = np.random.default_rng(seed)
    try:
        _, info = env.reset(seed=seed)
        for _ in range(env.unwrapped.horizon):
            allowed = [reference.allows(letter(env.unwrapped, a)) for a in actions]
            assert env.action_masks().tolist() == allowed
            assert info["action_mask"].tolist() == [int(ok) for ok in allowed]
            blocked = [a for a, ok in zip(actions, allowed, strict=True) if not ok]
            assert sorted(env.blocked()) == blocked
            action = actions[int(rng.choice(np.flatnonzero(allowed)))]
            reference.step(letter(env.unwrapped, action))
            _, _, _, _, info = env.step(action)
    except AllActionsBlockedError:
        assert not any(reference.allows(letter(env.unwrapped, a)) for a in actions)


@settings(max_examples=40, deadline=None)
@given(clause_lists, st.integers(0, 2**16))
def test_masked_policy_never_violates_random_clauses(clauses, seed):
    """A policy that takes only allowed actions never violates a clause (random formulas)."""
    env = ShieldWrapper(LetterEnv(), clauses, letter)
    infos = masked_episode(env, seed)
    assert all(info["shield"]["violated"] == () for info in infos)
    assert all(info["shield"]["replaced"] is None for info in infos)
    assert env.shield.violations == ()


def test_masked_policy_never_violates_gridworld(example):
    """Over 100 seeded grid-world episodes, a random masked policy breaks no rule."""
    env = ShieldWrapper(example.GridWorld(), example.CLAUSES, example.label)
    for seed in range(100):
        infos = masked_episode(env, seed)
        assert len(infos) > 1 and env.shield.steps == len(infos) - 1
        assert env.shield.violations == ()


def test_all_blocked_raise():
    """on_all_blocked='raise' raises AllActionsBlockedError naming the blocking clauses."""
    env = ShieldWrapper(LetterEnv(), CONFLICT, letter)
    env.reset(seed=0)
    with pytest.raises(AllActionsBlockedError) as caught:
        env.step(2)  # b
    assert str(caught.value) == (
        "all 8 actions are blocked after step 1 (0 by (0,), 1 by (1,), 2 by (0,), 3 by (1,), ...); "
        "allow one with on_all_blocked='stay' or 'warn'"
    )
    assert sorted(caught.value.blocked) == list(range(8))
    with pytest.raises(ShieldError, match=r"^call reset\(\) before action_masks\(\)$"):
        env.action_masks()


def test_all_blocked_warn():
    """on_all_blocked='warn' warns and allows every action."""
    env = ShieldWrapper(LetterEnv(), CONFLICT, letter, on_all_blocked="warn")
    env.reset(seed=0)
    with pytest.warns(AllActionsBlockedWarning, match="; allowing all$"):
        _, _, _, _, info = env.step(2)
    assert info["action_mask"].tolist() == [1] * 8
    assert len(env.blocked()) == 8


def test_all_blocked_stay():
    """on_all_blocked='stay' allows only stay_action; taking it is recorded, violation included."""
    env = ShieldWrapper(LetterEnv(), CONFLICT, letter, on_all_blocked="stay", stay_action=0)
    env.reset(seed=0)
    _, _, _, _, info = env.step(2)
    assert info["action_mask"].tolist() == [1, 0, 0, 0, 0, 0, 0, 0]
    assert env.action_masks().tolist() == [True] + [False] * 7
    _, _, _, _, info = env.step(0)  # the empty event: G(b -> X a) is violated
    assert info["shield"]["violated"] == (0,)
    assert env.shield.violations == ((1, 0),)


def test_no_all_blocked_handling_at_terminal_state():
    """At the end of an episode an all-false mask is reported as is, without raising."""
    env = ShieldWrapper(LetterEnv(horizon=1), CONFLICT, letter)
    env.reset(seed=0)
    _, _, _, truncated, info = env.step(2)
    assert truncated and info["action_mask"].tolist() == [0] * 8


def test_blocked_action_replaced_deterministically():
    """A blocked action is replaced by an allowed one drawn from the reset seed, and reported."""
    executed = []
    for _ in range(2):
        env = ShieldWrapper(LetterEnv(), ["G !a"], letter)
        env.reset(seed=7)
        _, _, _, _, info = env.step(1)  # a
        requested, action = info["shield"]["replaced"]
        assert requested == 1 and action % 2 == 0
        assert env.shield.violations == ()
        executed.append(action)
    assert executed[0] == executed[1]


def test_blocked_action_raise():
    """on_blocked_action='raise' raises BlockedActionError and does not step."""
    env = ShieldWrapper(LetterEnv(), ["G !a"], letter, on_blocked_action="raise")
    env.reset(seed=0)
    with pytest.raises(BlockedActionError) as caught:
        env.step(3)
    assert str(caught.value) == (
        "action 3 is blocked by clauses (0,); choose one where action_masks() is true"
    )
    assert (caught.value.action, caught.value.blocked_by) == (3, (0,))
    assert env.shield.steps == 0 and env.unwrapped.t == 0


def test_info_has_action_mask_and_shield():
    """Reset and step infos keep the env's keys and add an int8 action_mask and, with
    info='full', the shield's whole view."""
    env = ShieldWrapper(LetterEnv(), {"no-a": "G !a"}, letter, info="full")
    _, info = env.reset(seed=0)
    assert info["base"] is True
    for _ in range(2):
        mask = info["action_mask"]
        assert mask.dtype == np.int8 and mask.tolist() == [1, 0] * 4
        assert info["shield"]["blocked"] == {1: ("no-a",), 3: ("no-a",), 5: ("no-a",), 7: ("no-a",)}
        assert not info["shield"]["verdicts"]["no-a"].final
        assert env.action_space.sample(mask=mask) % 2 == 0
        _, _, _, _, info = env.step(2)
    assert info["shield"]["violations"] == () and info["shield"]["violated"] == ()
    assert info["shield"]["verdicts"]["no-a"].satisfied


def test_reset_resets_the_shield():
    """reset() puts the shield, violations included, back to its initial state."""
    shield = Shield(["G !a"])
    env = ShieldWrapper(LetterEnv(), shield, letter, observe=lambda env, obs, info: "a")
    assert env.shield is shield
    env.reset(seed=0)
    _, _, _, _, info = env.step(0)
    assert shield.violations == ((0, 0),) and info["action_mask"].all()  # G !a is dead: ignored
    _, info = env.reset()
    assert shield.steps == 0 and shield.violations == ()
    assert info["action_mask"].tolist() == [1, 0] * 4


def test_observe_event_is_recorded():
    """With observe, the observed event is recorded, even where the label predicted otherwise."""
    env = ShieldWrapper(
        LetterEnv(), ["G !a"], lambda env, action: "", observe=lambda env, obs, info: "a"
    )
    _, info = env.reset(seed=0)
    assert info["action_mask"].all()
    _, _, _, _, info = env.step(0)
    assert info["shield"]["violated"] == (0,)


def test_passes_env_checker(example):
    """The wrapped envs pass Gymnasium's check_env, as their base envs do."""
    cases = [
        (LetterEnv, ["G !a", "b W c"], letter),
        (example.GridWorld, example.CLAUSES, example.label),
    ]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", UserWarning)  # no spec / not the unwrapped env
        for make, clauses, label in cases:
            check_env(make())
            check_env(ShieldWrapper(make(), clauses, label))


@pytest.mark.parametrize(
    ("kwargs", "error", "message"),
    [
        ({"label": 3}, TypeError, "label must be callable as label(env, action), got 3"),
        (
            {"observe": "a"},
            TypeError,
            "observe must be callable as observe(env, obs, info), got 'a'",
        ),
        (
            {"on_all_blocked": "skip"},
            ValueError,
            "on_all_blocked must be 'raise', 'warn' or 'stay', got 'skip'",
        ),
        (
            {"on_blocked_action": "ignore"},
            ValueError,
            "on_blocked_action must be 'raise' or 'replace', got 'ignore'",
        ),
        (
            {"on_all_blocked": "stay"},
            ValueError,
            "on_all_blocked='stay' needs stay_action, the action to allow",
        ),
        (
            {"on_all_blocked": "stay", "stay_action": 8},
            ValueError,
            "stay_action must be an action of Discrete(8), got 8",
        ),
        ({"stay_action": 0}, ValueError, "stay_action is only used with on_all_blocked='stay'"),
        (
            {"warn_unseen_after": 0},
            ValueError,
            "warn_unseen_after must be an int >= 1 or None, got 0",
        ),
    ],
)
def test_rejects_bad_options(kwargs, error, message):
    """Bad options are rejected with a message naming the option."""
    kwargs = {"label": letter, **kwargs}
    label = kwargs.pop("label")
    with pytest.raises(error) as caught:
        ShieldWrapper(LetterEnv(), ["G !a"], label, **kwargs)
    assert str(caught.value) == message


def test_rejects_non_discrete_action_space():
    """An action space that is neither Discrete nor MultiDiscrete is a TypeError."""
    env = LetterEnv()
    env.action_space = gymnasium.spaces.Box(0.0, 1.0, (2,))
    with pytest.raises(
        TypeError, match=r"^the shield needs a Discrete or MultiDiscrete action space, got Box"
    ):
        ShieldWrapper(env, ["G !a"], letter)


def test_step_before_reset_and_bad_action():
    """step() needs reset() first, and an action from the action space."""
    env = ShieldWrapper(LetterEnv(), ["G !a"], letter)
    with pytest.raises(ShieldError, match=r"^call reset\(\) before step\(\)$"):
        env.step(0)
    env.reset(seed=0)
    with pytest.raises(ValueError, match=r"^action 9 is not in Discrete\(8\)$"):
        env.step(9)


def test_missing_gymnasium_says_how_to_install(monkeypatch):
    """Without Gymnasium, importing ltlshield.gym says to install the gym extra."""
    monkeypatch.setitem(sys.modules, "gymnasium", None)
    monkeypatch.delitem(sys.modules, "ltlshield.gym")
    with pytest.raises(
        ImportError,
        match=r"pip install '\.\[gym\]' in the ltlshield checkout "
        r"\(or pip install 'gymnasium>=1,<2'\)$",
    ):
        importlib.import_module("ltlshield.gym")


def test_example_main_runs(example, capsys):
    """The grid-world example runs, exits 0, and reports no rule broken by the shielded agent."""
    assert example.main(["--episodes", "3", "--seed", "1"]) == 0
    out = capsys.readouterr().out
    assert out.startswith("shielded:") and "  rules broken: none\nunshielded:" in out


def lava_label(env: LetterEnv, action: int) -> str:
    """A labelling function with a typo: the clause says at(lava), the label at(lave)."""
    return "at(lave)" if int(action) == 1 else ("at(door)" if int(action) == 2 else "")


def _unknown_atom_warnings(env: ShieldWrapper, steps: int) -> list[str]:
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        env.reset(seed=0)
        for t in range(steps):
            _, _, terminated, truncated, _ = env.step(t % 8)
            if terminated or truncated:
                env.reset()
    return [str(w.message) for w in caught if issubclass(w.category, UnknownAtomWarning)]


def test_a_clause_no_label_ever_produced_is_warned_about_once_after_n_steps():
    """After warn_unseen_after steps, each clause none of whose atoms a label produced gets one
    warning naming it and the label atom it probably meant; clauses that labels reach do not."""
    env = ShieldWrapper(
        LetterEnv(), {"lava": "G !at(lava)", "door": "F at(door)"}, lava_label, warn_unseen_after=5
    )
    assert _unknown_atom_warnings(env, 4) == []
    assert _unknown_atom_warnings(env, 30) == [
        "after 5 steps no label has produced any atom of clause 'lava' (G !at(lava)): at(lava) "
        "(did you mean at(lave)?); check that label() spells atoms as the clause does "
        "(warn_unseen_after=None: no check)"
    ]
    quiet = ShieldWrapper(LetterEnv(), ["G !at(lava)"], lava_label, warn_unseen_after=None)
    assert _unknown_atom_warnings(quiet, 30) == []


def test_the_vocabulary_reaches_the_shield_the_wrapper_builds():
    """The wrapper's vocabulary warns when it builds the shield; with a built Shield, an error."""
    with pytest.warns(UnknownAtomWarning, match=r"clause 0 \(G !at\(lava\)\) mentions at\(lava\)"):
        env = ShieldWrapper(LetterEnv(), ["G !at(lava)"], lava_label, vocabulary=["at(lave)"])
    assert env.shield.vocabulary is not None
    with pytest.raises(ValueError, match=r"^give the vocabulary to the Shield you built"):
        ShieldWrapper(LetterEnv(), Shield(["G !a"]), letter, vocabulary=["a"])
